#include <gtest/gtest.h>

#include "Core/Tracking/Distrust.h"
#include "Support/RandomPoses.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::Random;
using testing::SyntheticSetup;

TEST(DistrustTest, ErrorFreeLoopIsIdentity) {
  Random random(10);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  for (int i = 0; i < 20; ++i) {
    const HandEyeStation s = setup.TrueStation(setup.RandomShaftToEmTracker(random, kPi));
    const Rigid3 loop = DistrustLoop(setup.shaftToShaftBody, setup.emTrackerToEmBody,
                                     s.shaftBodyToTracker, s.emBodyToTracker, s.shaftToEmTracker);
    const Distrust d = DistrustOfLoop(loop);
    EXPECT_LT(d.value, 1e-9);
  }
}

TEST(DistrustTest, KnownSensorErrorGivesKnownDistrust) {
  Random random(11);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  HandEyeStation s = setup.TrueStation(setup.RandomShaftToEmTracker(random, 1.0));
  // The EM sensor reports a pose moved by 3 mm along its own x and turned by 2° about its z:
  // the loop is exactly that error (inverted), so δ = 3 + 3 · 2 = 9.
  Rigid3 error = Rigid3::Identity();
  error.linear() = Eigen::AngleAxisd(RadFromDeg(2.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  error.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  s.shaftToEmTracker = s.shaftToEmTracker * error;
  const Distrust d =
      DistrustOfLoop(DistrustLoop(setup.shaftToShaftBody, setup.emTrackerToEmBody,
                                  s.shaftBodyToTracker, s.emBodyToTracker, s.shaftToEmTracker));
  EXPECT_NEAR(d.translation_mm, 3.0, 1e-9);
  EXPECT_NEAR(d.rotation_deg, 2.0, 1e-9);
  EXPECT_NEAR(d.value, 9.0, 1e-9);
  EXPECT_NEAR(DistrustOfLoop(error, 1.0).value, 5.0, 1e-9);
}

}  // namespace
}  // namespace emtrust
