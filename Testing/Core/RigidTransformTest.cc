#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/RigidTransform.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::RandomPose;

TEST(RigidTransformTest, InverseOfInverseIsIdentity) {
  Random random(1);
  for (int i = 0; i < 100; ++i) {
    const Rigid3 pose = RandomPose(random, 500.0);
    EXPECT_TRUE(PosesNear(pose.inverse().inverse(), pose, 1e-12, 1e-12));
    EXPECT_TRUE(PosesNear(pose * pose.inverse(), Rigid3::Identity(), 1e-12, 1e-12));
  }
}

TEST(RigidTransformTest, CompositionIsSequentialApplication) {
  Random random(2);
  const Rigid3 shaftToShaftBody = RandomPose(random, 50.0);
  const Rigid3 shaftBodyToTracker = RandomPose(random, 500.0);
  const Eigen::Vector3d pointInShaft(1.0, -2.0, 3.0);
  const Rigid3 shaftToTracker = shaftBodyToTracker * shaftToShaftBody;
  EXPECT_LT((shaftToTracker * pointInShaft - shaftBodyToTracker * (shaftToShaftBody * pointInShaft))
                .norm(),
            1e-12);
}

TEST(RigidTransformTest, RotationAngleIsExactNearZeroAndPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -3).normalized();
  for (double angle : {0.0, 1e-12, 1e-8, 1e-4, 0.5, 2.0, kPi - 1e-4, kPi - 1e-8, kPi}) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_NEAR(RotationAngle(r), angle, 1e-12) << "angle " << angle;
  }
}

TEST(RigidTransformTest, RotationAngleIsTheSameForQAndMinusQ) {
  Random random(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q(testing::RandomRotation(random));
    const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_NEAR(RotationAngle(q.toRotationMatrix()), RotationAngle(minusQ.toRotationMatrix()),
                1e-12);
  }
}

TEST(RigidTransformTest, CheckAcceptsRotationsAndReportsDeviation) {
  Random random(4);
  const Rigid3 pose = RandomPose(random, 100.0);
  Eigen::Matrix4d rounded = pose.matrix();
  rounded.topLeftCorner<3, 3>() *= 1.0 + 1e-5;  // a file's last digit off
  const RigidCheck check = CheckRigid(rounded);
  EXPECT_TRUE(check.ok());
  EXPECT_NEAR(check.orthonormalityError, std::sqrt(3.0) * 2e-5, 1e-7);
  EXPECT_TRUE(PosesNear(Orthonormalized(rounded), pose, 1e-12, 1e-9));
}

TEST(RigidTransformTest, OrthonormalizedIsNearestRotation) {
  Random random(5);
  const Rigid3 pose = RandomPose(random, 100.0);
  Eigen::Matrix4d noisy = pose.matrix();
  noisy(0, 1) += 1e-4;
  const Rigid3 fixed = Orthonormalized(noisy);
  EXPECT_NEAR((fixed.linear().transpose() * fixed.linear() - Eigen::Matrix3d::Identity()).norm(),
              0.0, 1e-14);
  EXPECT_NEAR(fixed.linear().determinant(), 1.0, 1e-14);
  EXPECT_TRUE(PosesNear(fixed, pose, 0.0, 1e-4));
}

TEST(RigidTransformTest, RejectsNonFiniteScaledShearedAndReflected) {
  Eigen::Matrix4d nan = Eigen::Matrix4d::Identity();
  nan(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckRigid(nan).status, RigidStatus::kNonFinite);

  Eigen::Matrix4d inf = Eigen::Matrix4d::Identity();
  inf(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CheckRigid(inf).status, RigidStatus::kNonFinite);

  Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
  scaled.topLeftCorner<3, 3>() *= 0.2;  // an ImageToProbe with pixel spacing is not rigid
  EXPECT_EQ(CheckRigid(scaled).status, RigidStatus::kNotOrthonormal);

  Eigen::Matrix4d sheared = Eigen::Matrix4d::Identity();
  sheared(0, 1) = 0.1;
  EXPECT_EQ(CheckRigid(sheared).status, RigidStatus::kNotOrthonormal);

  Eigen::Matrix4d reflected = Eigen::Matrix4d::Identity();
  reflected(2, 2) = -1.0;
  EXPECT_EQ(CheckRigid(reflected).status, RigidStatus::kReflection);

  Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
  projective(3, 0) = 0.5;
  EXPECT_EQ(CheckRigid(projective).status, RigidStatus::kBadBottomRow);
}

TEST(RigidTransformTest, MakeRigidNamesTheSourceInItsError) {
  Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity() * 2.0;
  scaled(3, 3) = 1.0;
  try {
    MakeRigid(scaled, "rec.igs.mha: frame 7: ProbeToTrackerTransform");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("rec.igs.mha: frame 7: ProbeToTrackerTransform"), std::string::npos);
    EXPECT_NE(message.find("not orthonormal"), std::string::npos) << message;
  }
  Rigid3 untouched = Rigid3::Identity();
  RigidCheck check;
  EXPECT_FALSE(TryMakeRigid(scaled, {}, &untouched, &check));
  EXPECT_EQ(check.status, RigidStatus::kNotOrthonormal);
}

TEST(RigidTransformTest, InterpolateHitsEndpointsAndMidpoint) {
  Random random(6);
  const Rigid3 from = RandomPose(random, 100.0);
  const Eigen::Vector3d axis = testing::RandomUnitVector(random);
  Rigid3 to = Rigid3::Identity();
  to.linear() = from.linear() * Eigen::AngleAxisd(1.2, axis).toRotationMatrix();
  to.translation() = from.translation() + Eigen::Vector3d(10, -20, 30);

  EXPECT_TRUE(PosesNear(Interpolate(from, to, 0.0), from, 1e-12, 1e-12));
  EXPECT_TRUE(PosesNear(Interpolate(from, to, 1.0), to, 1e-12, 1e-12));
  Rigid3 middle = Rigid3::Identity();
  middle.linear() = from.linear() * Eigen::AngleAxisd(0.3, axis).toRotationMatrix();
  middle.translation() = from.translation() + 0.25 * Eigen::Vector3d(10, -20, 30);
  EXPECT_TRUE(PosesNear(Interpolate(from, to, 0.25), middle, 1e-12, 1e-12));
}

TEST(RigidTransformTest, InterpolateTakesTheShorterArcWhateverTheQuaternionSigns) {
  const Rigid3 from = Rigid3::Identity();
  Rigid3 to = Rigid3::Identity();
  to.linear() = Eigen::AngleAxisd(RadFromDeg(350.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Rigid3 middle = Interpolate(from, to, 0.5);
  EXPECT_NEAR(RotationAngle(middle), RadFromDeg(5.0), 1e-12);
}

}  // namespace
}  // namespace emtrust
