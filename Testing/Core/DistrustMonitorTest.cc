#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "Core/Tracking/DistrustMonitor.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

class DistrustMonitorTest : public ::testing::Test {
 protected:
  DistrustMonitorTest() : random_(30), setup_(SyntheticSetup::Make(random_)) {
    settings_.shaftToShaftBody = setup_.shaftToShaftBody;
    settings_.emTrackerToEmBody = setup_.emTrackerToEmBody;
    settings_.threshold = 5.0;
    station_ = setup_.TrueStation(setup_.RandomShaftToEmTracker(random_, 1.0));
    tipToEmTracker_ = station_.shaftToEmTracker * setup_.tipToShaft;
  }

  void FeedOptical(DistrustMonitor& monitor, double time_s, TransformStatus status) const {
    monitor.AddShaftBodyToTracker(time_s, station_.shaftBodyToTracker, status);
    monitor.AddEmBodyToTracker(time_s, station_.emBodyToTracker, TransformStatus::kOk);
  }

  Random random_;
  SyntheticSetup setup_;
  DistrustSettings settings_;
  HandEyeStation station_;
  Rigid3 tipToEmTracker_;
};

TEST_F(DistrustMonitorTest, UndistortedSampleIsOkAndTipIsUnchanged) {
  DistrustMonitor monitor(settings_);
  FeedOptical(monitor, 0.0, TransformStatus::kOk);
  FeedOptical(monitor, 0.02, TransformStatus::kOk);
  SampleResult result;
  monitor.Evaluate(0.01, station_.shaftToEmTracker, TransformStatus::kOk, &tipToEmTracker_,
                   TransformStatus::kOk, &result);
  EXPECT_EQ(result.state, TrustState::kOk) << result.reason;
  EXPECT_LT(result.distrust.value, 1e-9);
  ASSERT_TRUE(result.hasTip);
  EXPECT_TRUE(PosesNear(result.tipRedundToTracker, result.tipToTracker, 1e-9, 1e-12));
  EXPECT_TRUE(PosesNear(result.shaftToTracker, result.shaftCalibratedToTracker, 1e-9, 1e-12));
}

TEST_F(DistrustMonitorTest, DistortedSampleIsFlaggedAndTheTipCorrected) {
  settings_.redundancyMethod = RedundancyMethod::kRigid;
  DistrustMonitor monitor(settings_);
  FeedOptical(monitor, 0.0, TransformStatus::kOk);
  // A rigid distortion of the field near both sensors (transmitter coordinates).
  Rigid3 distortion = Rigid3::Identity();
  distortion.linear() =
      Eigen::AngleAxisd(RadFromDeg(2.0), Eigen::Vector3d::UnitY()).toRotationMatrix();
  distortion.translation() = Eigen::Vector3d(3.0, 1.0, 0.0);
  const Rigid3 shaftMeasured = distortion * station_.shaftToEmTracker;
  const Rigid3 tipMeasured = distortion * tipToEmTracker_;
  SampleResult result;
  monitor.Evaluate(0.0, shaftMeasured, TransformStatus::kOk, &tipMeasured, TransformStatus::kOk,
                   &result);
  EXPECT_EQ(result.state, TrustState::kDistorted);
  EXPECT_NEAR(result.distrust.rotation_deg, 2.0, 1e-9);
  EXPECT_GT(result.distrust.value, settings_.threshold);
  const Rigid3 tipTrue = station_.emBodyToTracker * setup_.emTrackerToEmBody * tipToEmTracker_;
  EXPECT_TRUE(PosesNear(result.tipRedundToTracker, tipTrue, 1e-9, 1e-12));
  EXPECT_GT(testing::TranslationDistance_mm(result.tipToTracker, tipTrue), 1.0);
}

TEST_F(DistrustMonitorTest, MissingInvalidOrStaleOpticalPosesGiveUnknownWithAReason) {
  settings_.maxPoseGap_s = 0.05;
  SampleResult result;
  {
    DistrustMonitor monitor(settings_);
    monitor.Evaluate(0.0, station_.shaftToEmTracker, TransformStatus::kOk, nullptr,
                     TransformStatus::kMissing, &result);
    EXPECT_EQ(result.state, TrustState::kUnknown);
    EXPECT_STREQ(result.reason, "ShaftBodyToTracker not received yet");
  }
  {
    DistrustMonitor monitor(settings_);
    FeedOptical(monitor, 0.0, TransformStatus::kInvalid);
    monitor.Evaluate(0.0, station_.shaftToEmTracker, TransformStatus::kOk, nullptr,
                     TransformStatus::kMissing, &result);
    EXPECT_EQ(result.state, TrustState::kUnknown);
    EXPECT_STREQ(result.reason, "ShaftBodyToTracker is INVALID");
  }
  {
    DistrustMonitor monitor(settings_);
    FeedOptical(monitor, 0.0, TransformStatus::kOk);
    monitor.Evaluate(0.2, station_.shaftToEmTracker, TransformStatus::kOk, nullptr,
                     TransformStatus::kMissing, &result);
    EXPECT_EQ(result.state, TrustState::kUnknown);
    EXPECT_STREQ(result.reason, "ShaftBodyToTracker is 0.200 s from the EM sample (limit 0.050 s)");
  }
  {
    DistrustMonitor monitor(settings_);
    FeedOptical(monitor, 0.0, TransformStatus::kOk);
    monitor.Evaluate(0.0, station_.shaftToEmTracker, TransformStatus::kOutOfVolume, nullptr,
                     TransformStatus::kMissing, &result);
    EXPECT_EQ(result.state, TrustState::kUnknown);
    EXPECT_STREQ(result.reason, "ShaftToEmTracker is OUT_OF_VOLUME");
  }
}

// The transducer turns at 0.5 rad/s and moves at 50 mm/s; the optical tracker samples at 60 Hz
// and the EM tracker at 40 Hz, off the optical grid. Interpolating the optical poses at each EM
// time leaves only the chord error of the shaft body's curved path,
// ≈ lever · (ω Δt)² / 8 ≈ 145 mm · (0.5/60)² / 8 ≈ 1.3 µm, where holding the nearest sample
// would be wrong by up to lever · ω · Δt / 2 ≈ 0.6 mm.
TEST_F(DistrustMonitorTest, OpticalPosesAreInterpolatedAtTheEmSampleTime) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, 0.3).normalized();
  auto shaftToEmTrackerAt = [&](double t) {
    Rigid3 pose = station_.shaftToEmTracker;
    pose.linear() = Eigen::AngleAxisd(0.5 * t, axis) * pose.linear();
    pose.translation() += Eigen::Vector3d(50.0 * t, 0.0, 0.0);
    return pose;
  };
  DistrustMonitor monitor(settings_);
  double worst_mm = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double opticalTime_s = i / 60.0;
    const HandEyeStation truth = setup_.TrueStation(shaftToEmTrackerAt(opticalTime_s));
    monitor.AddShaftBodyToTracker(opticalTime_s, truth.shaftBodyToTracker, TransformStatus::kOk);
    monitor.AddEmBodyToTracker(opticalTime_s, truth.emBodyToTracker, TransformStatus::kOk);
    const double emTime_s = (i - 1) / 40.0 + 0.005;  // behind the optical stream, off its grid
    if (emTime_s < 0.0 || emTime_s > opticalTime_s) continue;
    SampleResult result;
    monitor.Evaluate(emTime_s, shaftToEmTrackerAt(emTime_s), TransformStatus::kOk, nullptr,
                     TransformStatus::kMissing, &result);
    ASSERT_EQ(result.state, TrustState::kOk) << result.reason;
    worst_mm = std::max(worst_mm, result.distrust.translation_mm);
  }
  EXPECT_LT(worst_mm, 0.002);
  EXPECT_GT(worst_mm, 0.0);
}

TEST_F(DistrustMonitorTest, InvalidTipGivesNoCorrectionButKeepsTheDistrust) {
  DistrustMonitor monitor(settings_);
  FeedOptical(monitor, 0.0, TransformStatus::kOk);
  SampleResult result;
  monitor.Evaluate(0.0, station_.shaftToEmTracker, TransformStatus::kOk, &tipToEmTracker_,
                   TransformStatus::kInvalid, &result);
  EXPECT_EQ(result.state, TrustState::kOk);
  EXPECT_FALSE(result.hasTip);
}

// The shaft body hidden: no distrust, UNKNOWN — but the EM tip through the transmitter body is
// known, so a host can still show the B-scan there as not verified; it is not "corrected".
TEST_F(DistrustMonitorTest, WithoutTheShaftBodyTheSampleIsUnknownButItsRawTipIsKnown) {
  DistrustMonitor monitor(settings_);
  FeedOptical(monitor, 0.0, TransformStatus::kInvalid);
  SampleResult result;
  monitor.Evaluate(0.0, station_.shaftToEmTracker, TransformStatus::kOk, &tipToEmTracker_,
                   TransformStatus::kOk, &result);
  EXPECT_EQ(result.state, TrustState::kUnknown);
  EXPECT_NE(std::string(result.reason).find("ShaftBodyToTracker"), std::string::npos)
      << result.reason;
  ASSERT_TRUE(result.hasTip);
  const Rigid3 expected = station_.emBodyToTracker * settings_.emTrackerToEmBody * tipToEmTracker_;
  EXPECT_LT((result.tipToTracker.matrix() - expected.matrix()).norm(), 1e-9);
  EXPECT_LT((result.tipRedundToTracker.matrix() - expected.matrix()).norm(), 1e-9);
}

}  // namespace
}  // namespace emtrust
