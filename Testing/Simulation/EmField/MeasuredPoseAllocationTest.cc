// The simulator calls MeasuredPose per EM sample and sensor for hours of simulated time: once the
// scene is built, it must allocate nothing.
#include <gtest/gtest.h>

#include "DistortionTestScenes.h"
#include "Support/AllocationCounter.h"

namespace emtrust {
namespace {

TEST(MeasuredPoseAllocationTest, MeasuringWithPlateAndRodsAllocatesNothing) {
  const Rigid3 pose = testing::MidVolumeSensor();
  EmFieldScene scene = testing::SceneWithPlateBelow(pose.translation(), 150.0);
  scene.rods.push_back(testing::RodPassing(pose.translation(), 25.0));
  scene.rods.push_back(testing::RodPassing(pose.translation(), 60.0, Eigen::Vector3d::UnitX()));
  PoseFit fit;
  double sum_mm = 0.0;

  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {
    Rigid3 moved = pose;
    moved.translation().y() += 0.01 * i;
    sum_mm += MeasuredPose(moved, scene, &fit).translation().x();
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  EXPECT_GT(sum_mm, 0.0);
}

}  // namespace
}  // namespace emtrust
