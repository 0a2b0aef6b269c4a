// The state indicator shows what the scene model says: the state's colour over the panel, its
// name, sentence and reason, and the distrust numbers of a real pipeline.
#include <gtest/gtest.h>

#include <QApplication>
#include <QGridLayout>
#include <QLabel>
#include <memory>

#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "WidgetTesting.h"
#include "qSlicerEMTrustStateWidget.h"

namespace emtrust {
namespace {

using testing::CountColour;
using testing::Grab;
using testing::OnlineRig;
using testing::SaveScreenshot;
using testing::StateColour;

constexpr double kSample_s = 0.025;  // 40 Hz

QString Text(const qSlicerEMTrustStateWidget& widget, const char* label) {
  return widget.findChild<QLabel*>(label)->text();
}

// The share of the widget's pixels in the colour of `state`.
double ShareOf(QWidget& widget, TrustState state, const QString& screenshot) {
  const QImage image = Grab(widget);
  SaveScreenshot(image, screenshot);
  return double(CountColour(image, image.rect(), StateColour(state))) /
         (image.width() * image.height());
}

class StateWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override { widget_.resize(380, 230); }

  // Feeds the pipeline tracker samples at 40 Hz from `from_s` for `duration_s`.
  void Feed(double from_s, double duration_s) {
    for (double t = from_s; t < from_s + duration_s - 1e-9; t += kSample_s) {
      for (const Message& m : rig_.TrackingSample(t)) pipeline_.OnMessage(m, t);
      pipeline_.Tick(t);
    }
  }

  OnlineRig rig_;
  SceneModel model_;
  std::unique_ptr<SceneSink> writer_ = model_.NewWriter();
  OnlinePipeline pipeline_{rig_.settings, writer_.get()};
  qSlicerEMTrustStateWidget widget_;
};

TEST_F(StateWidgetTest, AloneItShowsUnknownInGreyWithNoNumbers) {
  EXPECT_GT(ShareOf(widget_, TrustState::kUnknown, "state-alone"), 0.6);
  EXPECT_EQ(Text(widget_, "stateLabel"), "UNKNOWN");
  EXPECT_EQ(Text(widget_, "distrustLabel"), QString::fromUtf8("–"));
  EXPECT_EQ(Text(widget_, "thresholdLabel"), QString::fromUtf8("–"));
}

TEST_F(StateWidgetTest, EachStateFillsThePanelInItsOverlayColourWithItsNameAndReason) {
  widget_.setSceneModel(&model_);
  const struct {
    TrustState state;
    const char* name;
    const char* reason;
  } cases[] = {
      {TrustState::kOk, "OK", ""},
      {TrustState::kDistorted, "DISTORTED", ""},
      {TrustState::kCorrected, "CORRECTED", ""},
      {TrustState::kUnknown, "UNKNOWN", "ShaftBodyToTracker silent for 0.312 s (limit 0.250 s)"}};
  QString sentences;
  for (const auto& c : cases) {
    writer_->SetState(c.state, c.reason, 1.0);
    model_.DispatchChanges();
    EXPECT_GT(ShareOf(widget_, c.state, QString("state-") + c.name), 0.6) << c.name;
    EXPECT_EQ(Text(widget_, "stateLabel"), c.name);
    EXPECT_EQ(Text(widget_, "reasonLabel"), c.reason);
    EXPECT_EQ(widget_.findChild<QLabel*>("reasonLabel")->isVisible(), *c.reason != '\0');
    const QString sentence = Text(widget_, "sentenceLabel");
    EXPECT_FALSE(sentence.isEmpty());
    EXPECT_FALSE(sentences.contains(sentence)) << "a sentence of its own for " << c.name;
    sentences += sentence + "\n";
  }
}

TEST_F(StateWidgetTest, ShowsTheDistrustOfARealPipelineWithItsPartsAndTheThreshold) {
  widget_.setSceneModel(&model_);
  widget_.setThreshold(rig_.settings.distrust.threshold);
  rig_.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);  // 5 mm, no rotation
  Feed(0.0, 0.5);
  model_.DispatchChanges();
  const double distrust = model_.Node(outputs::kDistrust)->value;
  EXPECT_GT(ShareOf(widget_, TrustState::kDistorted, "state-distorted-pipeline"), 0.6);
  EXPECT_EQ(Text(widget_, "stateLabel"), "DISTORTED");
  EXPECT_EQ(Text(widget_, "distrustLabel"), QString::number(distrust, 'f', 2));
  EXPECT_EQ(Text(widget_, "translationLabel"), "5.00 mm");
  EXPECT_EQ(Text(widget_, "rotationLabel"), QString::fromUtf8("0.00°"));
  EXPECT_EQ(Text(widget_, "thresholdLabel"), "1.00");
  widget_.setThreshold(2.5);
  EXPECT_EQ(Text(widget_, "thresholdLabel"), "2.50");
}

// With a bending calibration (a hinge at the rig's tip sensor) the tip's own distrust is shown,
// and a sample CORRECTED by the fused tip says so, not that the image corrected it.
TEST(StateWidgetBendingTest, ShowsTheTipsDistrustAndWhatCorrectedTheTip) {
  OnlineRig rig;
  rig.settings.tip = rig.HingeAtTheTip();
  rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  SceneModel model;
  std::unique_ptr<SceneSink> writer = model.NewWriter();
  OnlinePipeline pipeline(rig.settings, writer.get());
  qSlicerEMTrustStateWidget widget;
  widget.resize(380, 230);
  widget.setSceneModel(&model);
  EXPECT_FALSE(widget.findChild<QLabel*>("tipDistrustLabel")->isVisibleTo(&widget))
      << "no row before a tip distrust is known";
  for (double t = 0.0; t < 0.5; t += kSample_s) {
    for (const Message& m : rig.TrackingSample(t)) pipeline.OnMessage(m, t);
    pipeline.Tick(t);
  }
  model.DispatchChanges();
  EXPECT_GT(ShareOf(widget, TrustState::kCorrected, "state-corrected-fused"), 0.6);
  EXPECT_EQ(Text(widget, "stateLabel"), "CORRECTED");
  EXPECT_TRUE(widget.findChild<QLabel*>("tipDistrustLabel")->isVisibleTo(&widget));
  EXPECT_EQ(Text(widget, "tipDistrustLabel"), "5.00 mm");
  EXPECT_TRUE(Text(widget, "sentenceLabel").contains("bending model"))
      << Text(widget, "sentenceLabel").toStdString();
}

// The grid row of a label in the panel's values.
int RowOf(const qSlicerEMTrustStateWidget& widget, const char* label) {
  auto* layout = widget.findChild<QGridLayout*>("valuesLayout");
  int row = -1, column = -1, rowSpan = 0, columnSpan = 0;
  const int index = layout->indexOf(widget.findChild<QLabel*>(label));
  if (index >= 0) layout->getItemPosition(index, &row, &column, &rowSpan, &columnSpan);
  return row;
}

// Fed samples of a hinge rig whose tip sensor is 5 mm off, through a pipeline with the given
// largest σ of a fused tip that may correct.
void FeedTheHingeRig(double maxFusedSigma_mm, SceneModel* model) {
  OnlineRig rig;
  rig.settings.tip = rig.HingeAtTheTip();
  rig.settings.tip->maxFusedSigma_mm = maxFusedSigma_mm;
  rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  std::unique_ptr<SceneSink> writer = model->NewWriter();
  OnlinePipeline pipeline(rig.settings, writer.get());
  for (double t = 0.0; t < 0.5; t += kSample_s) {
    for (const Message& m : rig.TrackingSample(t)) pipeline.OnMessage(m, t);
    pipeline.Tick(t);
  }
}

// Where the tip distrust sets the state, its row and threshold come first in large type, the
// fused tip's σ and its limit under it, and δ after them as the shaft's.
TEST(StateWidgetBendingTest, LeadsWithTheTipDistrustThatSetsTheStateAndShowsTheFusedSigma) {
  SceneModel model;
  FeedTheHingeRig(2.0, &model);
  qSlicerEMTrustStateWidget widget;
  widget.resize(380, 260);
  widget.setSceneModel(&model);
  model.DispatchChanges();
  EXPECT_EQ(RowOf(widget, "distrustLabel"), 0) << "δ first while nothing says the tip leads";
  widget.setTipThresholds(3.0, true, 2.0);
  widget.show();
  QApplication::processEvents();
  widget.resize(widget.minimumSizeHint().expandedTo(QSize(380, 260)));  // as a layout would
  SaveScreenshot(Grab(widget), "state-tip-leads");
  EXPECT_EQ(RowOf(widget, "tipDistrustLabel"), 0);
  EXPECT_EQ(RowOf(widget, "fusedSigmaLabel"), 1);
  EXPECT_EQ(RowOf(widget, "distrustLabel"), 2);
  EXPECT_EQ(Text(widget, "tipThresholdLabel"), "3.00 mm");
  EXPECT_EQ(Text(widget, "sigmaLimitLabel"), "2.00 mm");
  EXPECT_EQ(Text(widget, "distrustCaption"), "Shaft δ");
  const double sigma_mm = Text(widget, "fusedSigmaLabel").chopped(3).toDouble();
  EXPECT_GT(sigma_mm, 0.0) << Text(widget, "fusedSigmaLabel").toStdString();
  EXPECT_LE(sigma_mm, 2.0) << "CORRECTED only within the limit";
  EXPECT_GT(widget.findChild<QLabel*>("tipDistrustLabel")->font().pointSize(),
            widget.findChild<QLabel*>("distrustLabel")->font().pointSize());
}

// A fused tip beyond the σ limit corrects nothing: DISTORTED, the measured tip shown, no σ.
TEST(StateWidgetBendingTest, AnUncertainFusedTipLeavesItDistortedWithTheMeasuredTip) {
  SceneModel model;
  FeedTheHingeRig(1e-3, &model);
  qSlicerEMTrustStateWidget widget;
  widget.resize(380, 260);
  widget.setSceneModel(&model);
  widget.setTipThresholds(3.0, true, 1e-3);
  model.DispatchChanges();
  EXPECT_EQ(Text(widget, "stateLabel"), "DISTORTED");
  EXPECT_TRUE(Text(widget, "sentenceLabel").contains("measured one"))
      << Text(widget, "sentenceLabel").toStdString();
  EXPECT_TRUE(Text(widget, "reasonLabel").contains("uncertain"))
      << Text(widget, "reasonLabel").toStdString();
  EXPECT_EQ(Text(widget, "fusedSigmaLabel"), QString::fromUtf8("–"));
}

TEST_F(StateWidgetTest, AStalledUpstreamTurnsItUnknownWithTheReasonAndNoStaleNumbers) {
  widget_.setSceneModel(&model_);
  Feed(0.0, 0.5);
  model_.DispatchChanges();
  EXPECT_EQ(Text(widget_, "stateLabel"), "OK");
  EXPECT_EQ(Text(widget_, "translationLabel"), "0.00 mm");
  pipeline_.Tick(0.5 + 2 * rig_.settings.staleLimit_s);
  model_.DispatchChanges();
  EXPECT_GT(ShareOf(widget_, TrustState::kUnknown, "state-stale"), 0.6);
  EXPECT_EQ(Text(widget_, "stateLabel"), "UNKNOWN");
  EXPECT_TRUE(Text(widget_, "reasonLabel").contains("silent for"))
      << Text(widget_, "reasonLabel").toStdString();
  EXPECT_EQ(Text(widget_, "distrustLabel"), QString::fromUtf8("–"));
  EXPECT_EQ(Text(widget_, "translationLabel"), QString::fromUtf8("–"));
  EXPECT_EQ(Text(widget_, "rotationLabel"), QString::fromUtf8("–"));
}

TEST_F(StateWidgetTest, AttachedLateItShowsTheModelsCurrentStateAtOnce) {
  Feed(0.0, 0.2);
  model_.DispatchChanges();
  widget_.setSceneModel(&model_);
  EXPECT_EQ(Text(widget_, "stateLabel"), "OK");
  EXPECT_EQ(Text(widget_, "translationLabel"), "0.00 mm");
}

}  // namespace
}  // namespace emtrust
