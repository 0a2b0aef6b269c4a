#include <gtest/gtest.h>

#include "Core/Calibration/DualQuaternion.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;

TEST(DualQuaternionTest, RoundTripsRigidTransforms) {
  Random random(11);
  for (int i = 0; i < 100; ++i) {
    const Rigid3 pose = testing::RandomPose(random, 500.0);
    EXPECT_TRUE(PosesNear(DualQuaternion::FromRigid(pose).ToRigid(), pose, 1e-12, 1e-12));
  }
}

TEST(DualQuaternionTest, NegatedIsTheSameTransform) {
  Random random(12);
  for (int i = 0; i < 100; ++i) {
    const Rigid3 pose = testing::RandomPose(random, 500.0);
    EXPECT_TRUE(PosesNear((-DualQuaternion::FromRigid(pose)).ToRigid(), pose, 1e-12, 1e-12));
  }
}

TEST(DualQuaternionTest, DualPartIsOrthogonalToRealPart) {
  Random random(13);
  const DualQuaternion q = DualQuaternion::FromRigid(testing::RandomPose(random, 500.0));
  EXPECT_NEAR(q.real.norm(), 1.0, 1e-15);
  EXPECT_NEAR(q.real.coeffs().dot(q.dual.coeffs()), 0.0, 1e-12);
}

TEST(DualQuaternionTest, ToRigidAcceptsAScaledPair) {
  Random random(14);
  const Rigid3 pose = testing::RandomPose(random, 500.0);
  DualQuaternion scaled = DualQuaternion::FromRigid(pose);
  scaled.real.coeffs() *= 3.0;
  scaled.dual.coeffs() *= 3.0;
  EXPECT_TRUE(PosesNear(scaled.ToRigid(), pose, 1e-12, 1e-12));
}

TEST(DualQuaternionTest, HalfTurnRoundTrips) {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() =
      Eigen::AngleAxisd(kPi, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(10.0, -20.0, 300.0);
  EXPECT_TRUE(PosesNear(DualQuaternion::FromRigid(pose).ToRigid(), pose, 1e-12, 1e-12));
}

}  // namespace
}  // namespace emtrust
