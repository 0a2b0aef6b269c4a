// The settings panel shows the session's tuning, and each control changes it and with it what
// the running pipeline decides: a distrust between the old and the new threshold turns from
// DISTORTED to OK.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>

#include "Host/OnlineSession.h"
#include "Scene/SceneModel.h"
#include "UpstreamRig.h"
#include "WidgetTesting.h"
#include "qSlicerEMTrustSettingsWidget.h"

namespace emtrust {
namespace {

using testing::Find;
using testing::Grab;
using testing::SaveScreenshot;
using testing::UpstreamRig;
using testing::WaitUntil;

TEST(SettingsWidget, AloneItShowsTheDefaultsDisabled) {
  qSlicerEMTrustSettingsWidget widget;
  SaveScreenshot(Grab(widget), "settings-alone");
  EXPECT_FALSE(widget.isEnabled());
  const PipelineTuning defaults;
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>(widget, "rotationWeightSpinBox")->value(),
                   defaults.rotationWeight_mmPerDeg);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>(widget, "staleLimitSpinBox")->value(),
                   defaults.staleLimit_s);
  EXPECT_EQ(Find<QComboBox>(widget, "redundancyMethodComboBox")->currentText(),
            ToString(defaults.redundancyMethod));
  EXPECT_EQ(Find<QCheckBox>(widget, "visionCorrectionCheckBox")->isChecked(),
            defaults.visionCorrection);
}

class SettingsWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override { widget_.setSession(&session_); }

  // The state of the newest evaluated update at or after `from_s`, waiting (bounded) for one.
  TrustState StateFrom(double from_s) {
    std::uint64_t cursor = 0;
    std::vector<DistrustSample> samples;
    const auto found = [&] {
      const DistrustSample* newest = nullptr;
      for (const DistrustSample& sample : samples) {
        if (sample.time_s >= from_s && sample.state != TrustState::kUnknown) newest = &sample;
      }
      return newest;
    };
    WaitUntil([&] {
      model_.ReadHistory(&cursor, &samples);
      return found() != nullptr;
    });
    return found() ? found()->state : TrustState::kUnknown;
  }

  UpstreamRig upstream_;
  SceneModel model_;
  OnlineSession session_{upstream_.Calibration(), &model_};
  qSlicerEMTrustSettingsWidget widget_;
};

TEST_F(SettingsWidgetTest, ItShowsTheSessionsTuning) {
  SaveScreenshot(Grab(widget_), "settings-session");
  EXPECT_TRUE(widget_.isEnabled());
  const PipelineTuning tuning = session_.tuning();
  EXPECT_DOUBLE_EQ(tuning.threshold, upstream_.rig.settings.distrust.threshold);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>(widget_, "thresholdSpinBox")->value(), tuning.threshold);
  EXPECT_EQ(Find<QComboBox>(widget_, "redundancyMethodComboBox")->currentText(), "Rigid");
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>(widget_, "staleLimitSpinBox")->value(),
                   tuning.staleLimit_s);
  EXPECT_FALSE(Find<QDoubleSpinBox>(widget_, "tipThresholdSpinBox")->isEnabled())
      << "no tip distrust without a bending calibration";
  EXPECT_FALSE(Find<QDoubleSpinBox>(widget_, "maxFusedSigmaSpinBox")->isEnabled());
}

// With a bending calibration the tip distrust's threshold and the fused tip's σ limit are
// shown from CALIB and change the running estimator.
TEST(SettingsWidgetBending, TheTipsThresholdAndTheSigmaLimitComeFromTheCalibrationAndRetune) {
  UpstreamRig upstream;
  SceneModel model;
  OnlineSession session(upstream.CalibrationWithBending(), &model);
  qSlicerEMTrustSettingsWidget widget;
  widget.setSession(&session);
  SaveScreenshot(Grab(widget), "settings-bending");
  QDoubleSpinBox* tipThreshold = Find<QDoubleSpinBox>(widget, "tipThresholdSpinBox");
  QDoubleSpinBox* maxSigma = Find<QDoubleSpinBox>(widget, "maxFusedSigmaSpinBox");
  ASSERT_TRUE(tipThreshold->isEnabled());
  EXPECT_DOUBLE_EQ(tipThreshold->value(), 3.0);
  EXPECT_DOUBLE_EQ(maxSigma->value(), 2.0);
  EXPECT_TRUE(session.tuning().tipDistrustSetsState);

  tipThreshold->setValue(4.5);
  maxSigma->setValue(1.25);
  EXPECT_DOUBLE_EQ(session.tuning().tipThreshold_mm, 4.5);
  EXPECT_DOUBLE_EQ(session.tuning().maxFusedSigma_mm, 1.25);
  EXPECT_TRUE(Find<QLabel>(widget, "errorLabel")->text().isEmpty());
}

TEST_F(SettingsWidgetTest, EachControlChangesItsFieldOfTheTuningAndTellsTheHost) {
  QSignalSpy applied(&widget_, &qSlicerEMTrustSettingsWidget::tuningApplied);
  const PipelineTuning before = session_.tuning();

  Find<QDoubleSpinBox>(widget_, "thresholdSpinBox")->setValue(2.5);
  EXPECT_DOUBLE_EQ(session_.tuning().threshold, 2.5);
  ASSERT_EQ(applied.count(), 1);
  EXPECT_DOUBLE_EQ(applied.last().at(0).value<PipelineTuning>().threshold, 2.5);

  Find<QDoubleSpinBox>(widget_, "rotationWeightSpinBox")->setValue(1.5);
  EXPECT_DOUBLE_EQ(session_.tuning().rotationWeight_mmPerDeg, 1.5);
  QComboBox* method = Find<QComboBox>(widget_, "redundancyMethodComboBox");
  method->setCurrentIndex(method->findText("Paper"));
  EXPECT_EQ(session_.tuning().redundancyMethod, RedundancyMethod::kPaper);
  Find<QDoubleSpinBox>(widget_, "staleLimitSpinBox")->setValue(0.5);
  EXPECT_DOUBLE_EQ(session_.tuning().staleLimit_s, 0.5);
  Find<QCheckBox>(widget_, "visionCorrectionCheckBox")->setChecked(!before.visionCorrection);
  EXPECT_EQ(session_.tuning().visionCorrection, !before.visionCorrection);
  EXPECT_EQ(applied.count(), 5);
  EXPECT_DOUBLE_EQ(session_.tuning().threshold, 2.5) << "the other fields kept";
  EXPECT_TRUE(Find<QLabel>(widget_, "errorLabel")->text().isEmpty());
}

TEST_F(SettingsWidgetTest, ANewThresholdChangesWhatThePipelineDecides) {
  upstream_.rig.emError.translation() = Eigen::Vector3d(1.5, 0.0, 0.0);  // distrust 1.5
  UpstreamSpec spec;
  spec.port = upstream_.server.port();
  session_.Connect(spec);
  ASSERT_TRUE(upstream_.Send(0.0, 1.0));
  EXPECT_EQ(StateFrom(0.95), TrustState::kDistorted) << "over the calibrated threshold of 1";

  Find<QDoubleSpinBox>(widget_, "thresholdSpinBox")->setValue(2.0);
  ASSERT_TRUE(upstream_.Send(1.0, 1.0));
  EXPECT_EQ(StateFrom(1.95), TrustState::kOk) << "under the threshold of 2";
}

}  // namespace
}  // namespace emtrust
