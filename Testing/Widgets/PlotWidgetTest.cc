// The distrust plot draws what the scene model's history holds: points at the pixels of their
// values and ages, the threshold's row, the state band's colours, gaps for unknown values, the
// true tip error's axis only with the truth, and every sample of a burst between two dispatches.
#include <gtest/gtest.h>

#include <QImage>
#include <cmath>
#include <memory>

#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "WidgetTesting.h"
#include "qSlicerEMTrustDistrustPlotWidget.h"

namespace emtrust {
namespace {

using testing::CountColour;
using testing::Grab;
using testing::OnlineRig;
using testing::RowRange;
using testing::RowsOf;
using testing::SaveScreenshot;
using testing::StateColour;

const QColor kDistrustColour(0, 90, 200);
const QColor kTipErrorColour(235, 120, 0);
const QColor kThresholdColour(200, 0, 160);
constexpr double kSample_s = 0.025;  // 40 Hz

class PlotWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    plot_.resize(800, 300);
    plot_.setSceneModel(&model_);
  }

  // One update as the pipeline's writer makes it: the scalars, then the state.
  void Write(double time_s, TrustState state, double distrust, double tipError_mm = NAN) {
    if (std::isfinite(distrust)) writer_->SetScalar(outputs::kDistrust, distrust, time_s);
    if (std::isfinite(tipError_mm)) writer_->SetScalar(scene::kTipError, tipError_mm, time_s);
    writer_->SetState(state, "", time_s);
  }

  // Where a value drawn `age_s` before the newest sample is expected: the column, and the row
  // of `value` on an axis whose top is `top`.
  int X(double age_s) const {
    const QRect area = plot_.plotArea();
    return area.right() - int(std::lround(age_s / plot_.timeWindow_s() * area.width()));
  }
  int Y(double value, double top) const {
    const QRect area = plot_.plotArea();
    const double f = std::min(1.0, value / top);
    return area.top() + area.height() - 1 - int(std::lround(f * (area.height() - 1)));
  }

  // Expects the series in `colour` at column x (±1 column) to pass through row y (±2 rows:
  // the pen is two pixels wide).
  void ExpectPointAt(const QImage& image, int x, int y, const QColor& colour) {
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx) {
      const RowRange rows = RowsOf(image, x + dx, y - 2, y + 2, colour);
      found = rows.first >= 0;
    }
    EXPECT_TRUE(found) << "no point at x " << x << ", y " << y;
  }

  QColor BandAt(const QImage& image, int x) const {
    return image.pixelColor(x, plot_.bandArea().center().y());
  }

  SceneModel model_;
  std::unique_ptr<SceneSink> writer_ = model_.NewWriter();
  qSlicerEMTrustDistrustPlotWidget plot_;
};

TEST_F(PlotWidgetTest, AloneItDrawsEmptyAxesWithoutTheTipErrorAxis) {
  qSlicerEMTrustDistrustPlotWidget alone;
  alone.resize(640, 240);
  const QImage image = Grab(alone);
  SaveScreenshot(image, "plot-alone");
  EXPECT_EQ(alone.sampleCount(), 0u);
  EXPECT_FALSE(alone.showsTipError());
  EXPECT_DOUBLE_EQ(alone.timeWindow_s(), 30.0);
  EXPECT_EQ(CountColour(image, alone.plotArea(), kDistrustColour), 0);
}

TEST_F(PlotWidgetTest, PointsOfARealPipelineSitAtTheirValuesAndAgesOverTheirStatesBand) {
  OnlineRig rig;
  std::unique_ptr<SceneSink> writer = model_.NewWriter();
  OnlinePipeline pipeline(rig.settings, writer.get());
  plot_.setThreshold(rig.settings.distrust.threshold);  // 1: the axis reaches 3
  const auto feed = [&](double from_s, double until_s) {
    for (double t = from_s; t < until_s - 1e-9; t += kSample_s) {
      for (const Message& m : rig.TrackingSample(t)) pipeline.OnMessage(m, t);
      pipeline.Tick(t);
    }
  };
  feed(0.0, 10.0);  // OK, distrust 0
  rig.emError.translation() = Eigen::Vector3d(0.0, 2.0, 0.0);
  feed(10.0, 20.0);  // DISTORTED, distrust 2
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-pipeline");

  const double top = plot_.distrustRange();
  EXPECT_DOUBLE_EQ(top, 3.0);
  const double newest_s = 20.0 - kSample_s;
  for (const double time_s : {2.0, 5.0, 9.0}) {
    ExpectPointAt(image, X(newest_s - time_s), Y(0.0, top), kDistrustColour);
    EXPECT_EQ(BandAt(image, X(newest_s - time_s)), StateColour(TrustState::kOk));
  }
  for (const double time_s : {11.0, 15.0, 19.0}) {
    ExpectPointAt(image, X(newest_s - time_s), Y(2.0, top), kDistrustColour);
    EXPECT_EQ(BandAt(image, X(newest_s - time_s)), StateColour(TrustState::kDistorted));
  }
  // The threshold's row, where the series is not.
  const RowRange threshold = RowsOf(image, X(newest_s - 5.0), plot_.plotArea().top(),
                                    plot_.plotArea().bottom(), kThresholdColour);
  EXPECT_EQ(threshold.first, Y(1.0, top));
  EXPECT_EQ(threshold.last, Y(1.0, top));
  // Before the first sample, nothing.
  EXPECT_EQ(BandAt(image, X(25.0)), QColor(Qt::white));
  EXPECT_FALSE(plot_.showsTipError());
}

// Where the tip distrust sets the state, it is the plot's line and the threshold is its own;
// δ stays as a grey second line, scaled so that its threshold falls on the same row.
TEST_F(PlotWidgetTest, TheTipDistrustThatSetsTheStateLeadsAndDeltaIsTheGreyLineBeside) {
  const QColor kSecondColour(150, 150, 160);
  plot_.setThreshold(1.0);
  plot_.setTipThreshold(3.0);
  for (double t = 0.0; t < 10.0; t += kSample_s) {
    writer_->SetScalar(outputs::kTipDistrust, t < 5.0 ? 1.5 : 6.0, t);
    Write(t, t < 5.0 ? TrustState::kOk : TrustState::kDistorted, 0.5);
  }
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-tip-leads");

  const double tipTop_mm = plot_.tipDistrustRange_mm();
  EXPECT_DOUBLE_EQ(tipTop_mm, 12.0) << "the round axis at or above 2.5 × the threshold";
  EXPECT_DOUBLE_EQ(plot_.distrustRange(), 4.0) << "δ's threshold of 1 on the row of 3 mm";
  const double newest_s = 10.0 - kSample_s;
  ExpectPointAt(image, X(newest_s - 2.0), Y(1.5, tipTop_mm), kDistrustColour);
  ExpectPointAt(image, X(newest_s - 8.0), Y(6.0, tipTop_mm), kDistrustColour);
  ExpectPointAt(image, X(newest_s - 8.0), Y(0.5, plot_.distrustRange()), kSecondColour);
  const RowRange threshold = RowsOf(image, X(newest_s - 3.0), plot_.plotArea().top(),
                                    plot_.plotArea().bottom(), kThresholdColour);
  EXPECT_EQ(threshold.first, Y(3.0, tipTop_mm));

  plot_.setTipThreshold(NAN);
  EXPECT_TRUE(std::isnan(plot_.tipDistrustRange_mm())) << "δ leads again";
}

TEST_F(PlotWidgetTest, EachStateHasItsColourInTheBand) {
  const TrustState states[] = {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected,
                               TrustState::kUnknown};
  for (int part = 0; part < 4; ++part) {
    for (double t = part * 5.0; t < (part + 1) * 5.0 - 1e-9; t += kSample_s) {
      Write(t, states[part], states[part] == TrustState::kUnknown ? NAN : 0.5);
    }
  }
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-states");
  const double newest_s = 20.0 - kSample_s;
  for (int part = 0; part < 4; ++part) {
    EXPECT_EQ(BandAt(image, X(newest_s - (part * 5.0 + 2.5))), StateColour(states[part]))
        << ToString(states[part]);
  }
}

TEST_F(PlotWidgetTest, UnknownValuesLeaveAGap) {
  plot_.setThreshold(1.0);
  for (double t = 0.0; t < 10.0 - 1e-9; t += kSample_s) {
    const bool unknown = t >= 4.0 && t < 6.0;
    Write(t, unknown ? TrustState::kUnknown : TrustState::kOk, unknown ? NAN : 0.8);
  }
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-gap");
  const QRect area = plot_.plotArea();
  const double newest_s = 10.0 - kSample_s;
  const QRect gap(X(newest_s - 5.8), area.top(), X(newest_s - 4.2) - X(newest_s - 5.8),
                  area.height());
  EXPECT_EQ(CountColour(image, gap, kDistrustColour), 0);
  EXPECT_EQ(BandAt(image, X(newest_s - 5.0)), StateColour(TrustState::kUnknown));
  ExpectPointAt(image, X(newest_s - 3.0), Y(0.8, 3.0), kDistrustColour);
  ExpectPointAt(image, X(newest_s - 7.0), Y(0.8, 3.0), kDistrustColour);
}

TEST_F(PlotWidgetTest, CorrectedAnnouncementsColourTheBandWithoutBreakingTheLine) {
  plot_.setThreshold(1.0);
  // DISTORTED EM samples at 40 Hz, and for the first 5 s the images thread's CORRECTED updates
  // (no values) at 25 Hz between them, some a little older than the newest EM sample: shown
  // CORRECTED while the frames are corrected, DISTORTED after (SceneModel's correction hold).
  double frame_s = 0.013;
  for (double t = 0.0; t < 10.0 - 1e-9; t += kSample_s) {
    Write(t, TrustState::kDistorted, 2.0);
    for (; frame_s < t + 0.01 && frame_s < 5.0; frame_s += 0.04)
      writer_->SetState(TrustState::kCorrected, "", frame_s);
  }
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-corrected");
  const double newest_s = 10.0 - kSample_s;
  for (int x = X(newest_s - 9.5); x <= X(0.0); ++x) {
    ASSERT_GE(RowsOf(image, x, Y(2.0, 3.0) - 1, Y(2.0, 3.0) + 1, kDistrustColour).first, 0)
        << "a gap at column " << x;
  }
  const QRect band = plot_.bandArea();
  EXPECT_GT(CountColour(image, band, StateColour(TrustState::kCorrected)), 0);
  EXPECT_GT(CountColour(image, band, StateColour(TrustState::kDistorted)), 0);
}

TEST_F(PlotWidgetTest, TheTrueTipErrorHasItsRightHandAxisOnlyWhileSamplesCarryIt) {
  plot_.setThreshold(1.0);
  const int plainWidth = plot_.plotArea().width();
  for (double t = 0.0; t < 10.0 - 1e-9; t += kSample_s) Write(t, TrustState::kOk, 0.5, 3.0);
  model_.DispatchChanges();
  ASSERT_TRUE(plot_.showsTipError());
  EXPECT_LT(plot_.plotArea().width(), plainWidth) << "room for the right-hand axis";
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-tip-error");
  const double top_mm = plot_.tipErrorRange_mm();
  EXPECT_DOUBLE_EQ(plot_.tipErrorLimit_mm(), 2.0);
  EXPECT_DOUBLE_EQ(top_mm, 6.0);
  const double newest_s = 10.0 - kSample_s;
  ExpectPointAt(image, X(newest_s - 5.0), Y(3.0, top_mm), kTipErrorColour);
  ExpectPointAt(image, X(newest_s - 5.0), Y(0.5, 3.0), kDistrustColour);
  // The 2 mm limit dashed over the threshold's row, and the axis' numbers right of the plot.
  ASSERT_EQ(Y(2.0, top_mm), Y(1.0, 3.0));
  const QRect limitRow(plot_.plotArea().left(), Y(2.0, top_mm), plot_.plotArea().width(), 1);
  EXPECT_GT(CountColour(image, limitRow, kTipErrorColour), plot_.plotArea().width() / 4);
  EXPECT_GT(CountColour(image, limitRow, kThresholdColour), plot_.plotArea().width() / 4);
  const QRect rightMargin(plot_.plotArea().right() + 2, 0, 48, plot_.height());
  EXPECT_GT(CountColour(image, rightMargin, kTipErrorColour), 0);

  // Without the truth (a real upstream), the axis goes once its last sample leaves the window.
  for (double t = 10.0; t < 45.0 - 1e-9; t += kSample_s) Write(t, TrustState::kOk, 0.5);
  model_.DispatchChanges();
  EXPECT_FALSE(plot_.showsTipError());
  EXPECT_EQ(plot_.plotArea().width(), plainWidth);
  const QImage plain = Grab(plot_);
  EXPECT_EQ(CountColour(plain, plain.rect(), kTipErrorColour), 0);
}

TEST_F(PlotWidgetTest, KeepsEverySampleOfABurstBetweenTwoDispatches) {
  plot_.setTimeWindow_s(2.0);  // ~9 columns between 40 Hz samples
  plot_.setThreshold(1.0);
  Write(0.0, TrustState::kOk, 0.5);
  model_.DispatchChanges();
  // One second of 40 Hz updates while the host does not dispatch, alternating state and value.
  constexpr int kBurst = 40;
  const auto stateOf = [](int i) { return i % 2 ? TrustState::kDistorted : TrustState::kOk; };
  const auto valueOf = [](int i) { return i % 2 ? 2.0 : 0.5; };
  for (int i = 1; i <= kBurst; ++i) Write(i * kSample_s, stateOf(i), valueOf(i));
  model_.DispatchChanges();
  EXPECT_EQ(plot_.sampleCount(), std::size_t(kBurst + 1));
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-burst");
  const double newest_s = kBurst * kSample_s;
  for (int i = 1; i <= kBurst; ++i) {
    const int x = X(newest_s - i * kSample_s);
    // Sample i colours the columns since the one before: three columns left of its own.
    EXPECT_EQ(BandAt(image, x - 3), StateColour(stateOf(i))) << "sample " << i;
    ExpectPointAt(image, x, Y(valueOf(i), 3.0), kDistrustColour);
  }
}

TEST_F(PlotWidgetTest, OnceTheRingWrapsTheNewestPointLeavesNothingAtTheOldestColumn) {
  plot_.setThreshold(1.0);
  for (double t = 0.0; t < 40.0 - 1e-9; t += kSample_s) Write(t, TrustState::kOk, 0.5);
  for (double t = 40.0; t < 41.0 - 1e-9; t += kSample_s) Write(t, TrustState::kDistorted, 2.5);
  model_.DispatchChanges();
  const QImage image = Grab(plot_);
  SaveScreenshot(image, "plot-wrapped");
  const QRect area = plot_.plotArea();
  for (int x = area.left(); x < area.left() + 3; ++x) {
    EXPECT_LT(RowsOf(image, x, Y(2.5, 3.0) - 2, Y(2.5, 3.0) + 2, kDistrustColour).first, 0)
        << "column " << x;
    ExpectPointAt(image, x + 1, Y(0.5, 3.0), kDistrustColour);
  }
  ExpectPointAt(image, X(0.0), Y(2.5, 3.0), kDistrustColour);
}

TEST_F(PlotWidgetTest, KeepsOnlyTheWindowAndStartsOverWhenTheClockGoesBack) {
  for (double t = 0.0; t < 60.0 - 1e-9; t += kSample_s) Write(t, TrustState::kOk, 0.5);
  model_.DispatchChanges();
  EXPECT_NEAR(double(plot_.sampleCount()), 30.0 / kSample_s + 1, 2.0);
  Write(1.0, TrustState::kOk, 0.5);  // a new session
  model_.DispatchChanges();
  EXPECT_EQ(plot_.sampleCount(), 1u);
}

}  // namespace
}  // namespace emtrust
