#include <gtest/gtest.h>

#include "Simulation/EmField/DipoleField.h"
#include "Simulation/EmField/FieldMatrix.h"
#include "Simulation/EmField/MeasuredPose.h"
#include "Simulation/EmField/PoseSolver.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;

// A pose in the paper's working volume (x 200–360 mm, y and z ±150 mm), any orientation.
Rigid3 WorkingVolumePose(Random& random) {
  std::uniform_real_distribution<double> x(200.0, 360.0);
  std::uniform_real_distribution<double> yz(-150.0, 150.0);
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = testing::RandomRotation(random);
  pose.translation() = Eigen::Vector3d(x(random), yz(random), yz(random));
  return pose;
}

TEST(PoseSolverTest, FieldMatrixIsTheCoilFieldsInSensorAxes) {
  Random random(10);
  const Rigid3 pose = WorkingVolumePose(random);
  const Eigen::Matrix3d expected = pose.linear().transpose() * DipoleKernel(pose.translation());
  EXPECT_LT((FieldMatrix(pose, {}) - expected).norm(), 1e-22);
}

TEST(PoseSolverTest, WithoutMetalTheMeasuredPoseIsTheTruePose) {
  Random random(11);
  for (int i = 0; i < 200; ++i) {
    const Rigid3 pose = WorkingVolumePose(random);
    PoseFit fit;
    EXPECT_TRUE(PosesNear(MeasuredPose(pose, {}, &fit), pose, 1e-9, 1e-9));
    EXPECT_TRUE(fit.converged);
    EXPECT_LT(fit.relativeResidual, 1e-12);
  }
}

TEST(PoseSolverTest, ConvergesFromAGuessCentimetresAndDegreesOff) {
  Random random(12);
  for (int i = 0; i < 200; ++i) {
    const Rigid3 pose = WorkingVolumePose(random);
    const Rigid3 guess = pose * testing::RandomNoise(random, 20.0, RadFromDeg(15.0));
    PoseFit fit;
    EXPECT_TRUE(PosesNear(SolvePose(FieldMatrix(pose, {}), guess, &fit), pose, 1e-9, 1e-9));
    EXPECT_TRUE(fit.converged);
  }
}

TEST(PoseSolverTest, TheMirroredHemisphereIsFoldedBackToPositiveX) {
  // K(−t) = K(t): from a guess near −t the solver finds −t, which must come back as t.
  Random random(13);
  const Rigid3 pose = WorkingVolumePose(random);
  Rigid3 mirroredGuess = pose;
  mirroredGuess.translation() = -pose.translation() + Eigen::Vector3d(3.0, -2.0, 1.0);
  EXPECT_TRUE(PosesNear(SolvePose(FieldMatrix(pose, {}), mirroredGuess), pose, 1e-9, 1e-9));
}

}  // namespace
}  // namespace emtrust
