#include <gtest/gtest.h>

#include <cmath>

#include "Core/Calibration/HandEyeCalibration.h"
#include "Core/Calibration/HandEyeTransmitter.h"
#include "Core/Geometry/InputError.h"
#include "HandEyeTestStations.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

HandEyeOptions WithTransmitter(TransmitterModel model) {
  HandEyeOptions options;
  options.transmitter = model;
  return options;
}

TEST(HandEyeTransmitterTest, SpreadOfOneRepeatedPoseIsZero) {
  Random random(61);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const EmBodySpread spread = MeasureEmBodySpread(setup.Stations(random, 10, kPi, true));
  EXPECT_TRUE(PosesNear(spread.meanEmBodyToTracker, setup.emBodyToTracker, 1e-9, 1e-12));
  EXPECT_LT(spread.maxPosition_mm, 1e-9);
  EXPECT_LT(spread.maxRotation_deg, 1e-9);
  EXPECT_TRUE(LooksStatic(spread, kPaperOpticalNoise));
}

TEST(HandEyeTransmitterTest, SpreadOfNoisyStaticBodyMatchesTheStatedNoise) {
  // The RMS deviation from the mean is √((n−1)/n) of the stated RMS; with 3(n−1) = 597 degrees
  // of freedom one sample of it is within ±3% (1σ) of that, so ±12% is four σ.
  Random random(62);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const EmBodySpread spread = MeasureEmBodySpread(setup.Stations(random, 200, kPi, false));
  const double dof = std::sqrt(199.0 / 200.0);
  EXPECT_NEAR(spread.rmsPosition_mm / (dof * kPaperOpticalNoise.position_mm), 1.0, 0.12);
  EXPECT_NEAR(spread.rmsRotation_deg / (dof * kPaperOpticalNoise.rotation_deg), 1.0, 0.12);
}

TEST(HandEyeTransmitterTest, AutoTakesStaticForAStillTransmitter) {
  for (double maxRotation_rad : {RadFromDeg(60.0), kPi}) {
    for (int seed = 1; seed <= 30; ++seed) {
      Random random(seed);
      const SyntheticSetup setup = SyntheticSetup::Make(random);
      const HandEyeResult result =
          CalibrateHandEye(setup.Stations(random, 20, maxRotation_rad, false));
      EXPECT_EQ(result.transmitterUsed, TransmitterModel::kStatic) << "seed " << seed;
      EXPECT_LT(result.emBodySpread.rmsPosition_mm, 1.5 * kPaperOpticalNoise.position_mm);
    }
  }
}

TEST(HandEyeTransmitterTest, NoiseFreeStaticStationsGiveTheTruthAndTheTransmitterPose) {
  for (int seed = 1; seed <= 10; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 20, seed % 2 ? kPi : RadFromDeg(60.0), true);
    const HandEyeResult result =
        CalibrateHandEye(stations, WithTransmitter(TransmitterModel::kStatic));
    EXPECT_TRUE(PosesNear(result.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9));
    EXPECT_TRUE(PosesNear(result.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9));
    EXPECT_TRUE(PosesNear(result.refinement.emBodyToTracker, setup.emBodyToTracker, 1e-9, 1e-9));
    EXPECT_LT(result.distrustThreshold, 1e-8);
    EXPECT_TRUE(result.refinement.converged);
  }
}

TEST(HandEyeTransmitterTest, AutoTakesMovingWhenTheTransmitterMovedAndMatchesTheMovingModel) {
  for (int seed = 1; seed <= 10; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = testing::StationsWithMovingTransmitter(random, setup, 20,
                                                                 RadFromDeg(60.0), 5.0, 2.0, false);
    const HandEyeResult automatic = CalibrateHandEye(stations);
    const HandEyeResult moving =
        CalibrateHandEye(stations, WithTransmitter(TransmitterModel::kMoving));
    EXPECT_EQ(automatic.transmitterUsed, TransmitterModel::kMoving) << "seed " << seed;
    EXPECT_TRUE(PosesNear(automatic.shaftToShaftBody, moving.shaftToShaftBody, 0.0, 0.0));
    EXPECT_GT(automatic.emBodySpread.rmsPosition_mm, 3.0);
  }
}

TEST(HandEyeTransmitterTest, AutoTakesMovingWhenTheTableWasBumpedOnce) {
  // Half the stations with the transmitter body moved by 3 mm and 1°: each station is then
  // 1.5 mm and 0.5° from the mean, beyond 3× the stated RMS (1.2 mm, 0.36°). A bump of under
  // twice that goes unnoticed, LooksStatic's documented limit.
  Random random(63);
  SyntheticSetup setup = SyntheticSetup::Make(random);
  auto stations = setup.Stations(random, 10, kPi, false);
  setup.emBodyToTracker.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  setup.emBodyToTracker.linear() *=
      Eigen::AngleAxisd(RadFromDeg(1.0), Eigen::Vector3d::UnitZ()).matrix();
  for (const HandEyeStation& s : setup.Stations(random, 10, kPi, false)) stations.push_back(s);
  EXPECT_EQ(CalibrateHandEye(stations).transmitterUsed, TransmitterModel::kMoving);
}

TEST(HandEyeTransmitterTest, ZeroStatedEmBodyNoiseTakesMovingAndForcedStaticIsAnError) {
  Random random(64);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 10, kPi, true);
  HandEyeOptions options;
  options.refinement.noise.emBody = {0.0, 0.0};
  EXPECT_EQ(CalibrateHandEye(stations, options).transmitterUsed, TransmitterModel::kMoving);
  options.transmitter = TransmitterModel::kStatic;
  EXPECT_THROW(CalibrateHandEye(stations, options), InputError);
}

}  // namespace
}  // namespace emtrust
