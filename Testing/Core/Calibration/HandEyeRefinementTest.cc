#include <gtest/gtest.h>

#include "Core/Calibration/HandEyeClosedForm.h"
#include "Core/Calibration/HandEyeRefinement.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

TEST(HandEyeRefinementTest, NeverWorsensTheClosedFormLoopCost) {
  for (double maxRotation_deg : {30.0, 60.0, 180.0}) {
    for (int seed = 1; seed <= 10; ++seed) {
      Random random(seed);
      const SyntheticSetup setup = SyntheticSetup::Make(random);
      const auto stations = setup.Stations(random, 20, RadFromDeg(maxRotation_deg), false);
      const HandEyeClosedForm start = SolveHandEyeClosedForm(stations);
      const HandEyeRefinement refined =
          RefineHandEye(stations, start.shaftToShaftBody, start.emTrackerToEmBody);
      const std::vector<Matrix6d> whitenings =
          LoopWhitenings(stations, start.shaftToShaftBody, start.emTrackerToEmBody, StationNoise{});
      const double closedFormCost =
          LoopCost(stations, start.shaftToShaftBody, start.emTrackerToEmBody, whitenings);
      const double refinedCost =
          LoopCost(stations, refined.shaftToShaftBody, refined.emTrackerToEmBody, whitenings);
      // Ceres' cost (automatic derivatives of its own loop) agrees with LoopCost.
      EXPECT_NEAR(refined.initialCost, closedFormCost, 1e-9 * closedFormCost);
      EXPECT_NEAR(refined.finalCost, refinedCost, 1e-9 * closedFormCost);
      EXPECT_LE(refinedCost, closedFormCost) << maxRotation_deg << "° seed " << seed;
      EXPECT_TRUE(refined.converged);
    }
  }
}

TEST(HandEyeRefinementTest, StaysAtTheTruthOnNoiseFreeStations) {
  Random random(41);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 10, kPi, true);
  const HandEyeRefinement refined =
      RefineHandEye(stations, setup.shaftToShaftBody, setup.emTrackerToEmBody);
  EXPECT_TRUE(PosesNear(refined.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9));
  EXPECT_TRUE(PosesNear(refined.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9));
}

TEST(HandEyeRefinementTest, ConvergesFromAFarStart) {
  // Several degrees and millimetres off, as a poor closed form on bad data might be.
  Random random(42);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 10, kPi, true);
  const Rigid3 x = setup.shaftToShaftBody * testing::RandomNoise(random, 10.0, RadFromDeg(5.0));
  const Rigid3 y = setup.emTrackerToEmBody * testing::RandomNoise(random, 10.0, RadFromDeg(5.0));
  const HandEyeRefinement refined = RefineHandEye(stations, x, y);
  EXPECT_TRUE(PosesNear(refined.shaftToShaftBody, setup.shaftToShaftBody, 1e-7, 1e-9));
  EXPECT_TRUE(PosesNear(refined.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-7, 1e-9));
}

}  // namespace
}  // namespace emtrust
