#include <gtest/gtest.h>

#include "Core/Calibration/HandEyeClosedForm.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

TEST(HandEyeClosedFormTest, NoiseFreeSmallRotationsRecoverXAndY) {
  for (int seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 10, RadFromDeg(30.0), true);
    const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations);
    EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9)) << seed;
    EXPECT_TRUE(PosesNear(solution.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9)) << seed;
  }
}

TEST(HandEyeClosedFormTest, NoiseFreeFullRangeRecoverXAndY) {
  for (int seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 10, kPi, true);
    const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations);
    EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9)) << seed;
    EXPECT_TRUE(PosesNear(solution.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9)) << seed;
  }
}

}  // namespace
}  // namespace emtrust
