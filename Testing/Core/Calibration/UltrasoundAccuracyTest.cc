#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "Core/Calibration/SingleWallCalibration.h"
#include "Core/Calibration/UltrasoundAccuracy.h"
#include "Core/Geometry/InputError.h"
#include "Support/SyntheticSingleWall.h"

namespace emtrust {
namespace {

using testing::Random;
using testing::SingleWallSetup;

// The paper's EM noise on a pose averaged over 10 samples.
const TrackerNoise kHeldPoseNoise{kPaperEmNoise.position_mm / std::sqrt(10.0),
                                  kPaperEmNoise.rotation_deg / std::sqrt(10.0)};

TEST(UltrasoundAccuracy, TrueCalibrationAndExactDataGiveZero) {
  Random random(1);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  const PointAccuracy accuracy =
      CheckPointTargets(setup.truth, setup.TargetObservations(random, 4, {0.0, 0.0}, 0.0));
  ASSERT_EQ(accuracy.errors_mm.size(), 20u);
  EXPECT_LT(accuracy.max_mm, 1e-9);
}

TEST(UltrasoundAccuracy, FiguresOfKnownErrors) {
  ScaledImagePose identity;
  std::vector<PointTargetObservation> targets(4);
  const double errors[] = {1.0, 2.0, 2.0, 3.0};
  for (int i = 0; i < 4; ++i) targets[i].targetInReference_mm = Eigen::Vector3d(0, errors[i], 0);
  const PointAccuracy accuracy = CheckPointTargets(identity, targets);
  EXPECT_DOUBLE_EQ(accuracy.mean_mm, 2.0);
  EXPECT_DOUBLE_EQ(accuracy.max_mm, 3.0);
  EXPECT_NEAR(accuracy.rms_mm, std::sqrt(18.0 / 4.0), 1e-15);
  EXPECT_NEAR(accuracy.sd_mm, std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_THROW(CheckPointTargets(identity, {}), InputError);
}

TEST(UltrasoundAccuracy, AverageHoldsMeansEachRunOfOneTargetAndPose) {
  std::vector<PointTargetObservation> frames(5);
  for (int i = 0; i < 5; ++i) {
    frames[i].target_px = Eigen::Vector2d(i, 2 * i);
    frames[i].tipToReference.translation() = Eigen::Vector3d(i, 0, 0);
    // Frames 0-2 image one target, 3-4 another 20 mm away (with 1 mm of measurement noise).
    frames[i].targetInReference_mm = Eigen::Vector3d(i < 3 ? 0.0 : 20.0, i % 2, 0);
  }
  frames[1].tipToReference.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).matrix();
  frames[2].tipToReference.linear() = Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitZ()).matrix();
  const std::vector<PointTargetObservation> holds = AverageHolds(frames);
  ASSERT_EQ(holds.size(), 2u);
  EXPECT_LT((holds[0].target_px - Eigen::Vector2d(1, 2)).norm(), 1e-12);
  EXPECT_LT((holds[1].target_px - Eigen::Vector2d(3.5, 7)).norm(), 1e-12);
  EXPECT_LT((holds[0].tipToReference.translation() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT(RotationAngle(holds[0].tipToReference.linear()), 1e-12);  // ±0.02 rad cancel
  EXPECT_LT((holds[1].targetInReference_mm - Eigen::Vector3d(20, 0.5, 0)).norm(), 1e-12);
}

// One bead fixed in the bath, the probe moved so that it shows in another region: a new hold.
TEST(UltrasoundAccuracy, AMovedProbeStartsANewHold) {
  std::vector<PointTargetObservation> frames(4);
  frames[2].tipToReference.translation() = Eigen::Vector3d(0, 20, 0);
  frames[3].tipToReference.translation() = Eigen::Vector3d(0, 20, 0);
  frames[3].tipToReference.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).matrix();
  EXPECT_EQ(AverageHolds(frames).size(), 3u);  // the last turned by 5.7°
}

// The paper's protocol on simulated data with the paper's EM noise: calibrate from 40 membrane
// views held for 10 frames each, then check with point targets in 5 regions from 4 other poses,
// each held and its pose averaged over 10 samples (a single sample's 1.4 mm RMS noise alone
// would put the check near 1.5 mm, whatever the calibration). The paper measured 1.69 mm RMS;
// the calibration's own error at the targets (probe poses true) is bounded separately.
TEST(UltrasoundAccuracy, PaperProtocolBeatsThePaperOnSimulatedData) {
  double sumOfSquares = 0.0, calibrationSumOfSquares = 0.0;
  int count = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    const SingleWallSetup setup = SingleWallSetup::Make(random);
    const SingleWallResult result = CalibrateSingleWall(
        setup.Observations(random, 40, 10, kPaperEmNoise, 0.5), setup.imageSize_px);
    const std::vector<PointTargetObservation> targets =
        setup.TargetObservations(random, 4, kHeldPoseNoise, 0.5);
    for (double e : CheckPointTargets(result.image, targets).errors_mm) sumOfSquares += e * e;
    for (const PointTargetObservation& target : targets) {
      const double e =
          (result.image.PixelToTip(target.target_px) - setup.truth.PixelToTip(target.target_px))
              .norm();
      calibrationSumOfSquares += e * e;
      ++count;
    }
  }
  const double rms_mm = std::sqrt(sumOfSquares / count);
  const double calibrationRms_mm = std::sqrt(calibrationSumOfSquares / count);
  RecordProperty("PaperProtocolRms_mm", std::to_string(rms_mm));
  RecordProperty("CalibrationRms_mm", std::to_string(calibrationRms_mm));
  std::printf("paper protocol: %.2f mm RMS; calibration alone: %.2f mm RMS\n", rms_mm,
              calibrationRms_mm);
  EXPECT_LT(rms_mm, 1.69);
  EXPECT_LT(calibrationRms_mm, 1.0);
}

}  // namespace
}  // namespace emtrust
