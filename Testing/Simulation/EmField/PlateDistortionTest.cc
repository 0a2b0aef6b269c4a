#include <gtest/gtest.h>

#include <vector>

#include "DistortionTestScenes.h"

namespace emtrust {
namespace {

using testing::ErrorOf;
using testing::MidVolumeSensor;
using testing::PoseError;
using testing::SceneWithPlateBelow;

TEST(PlateDistortionTest, ErrorsDecreaseWithHeightAboveThePlate) {
  // The image transmitter lies twice the plate's depth below the real one; the higher the sensor
  // above the plate, the farther the image and the weaker its field relative to the primary.
  const Rigid3 pose = MidVolumeSensor();
  double previousPosition_mm = 1e9, previousRotation_rad = 1e9;
  for (double height_mm : {50.0, 100.0, 150.0, 200.0, 250.0, 300.0}) {
    const PoseError error = ErrorOf(pose, SceneWithPlateBelow(pose.translation(), height_mm));
    EXPECT_LT(error.position_mm, previousPosition_mm);
    EXPECT_LT(error.rotation_rad, previousRotation_rad);
    previousPosition_mm = error.position_mm;
    previousRotation_rad = error.rotation_rad;
  }
}

TEST(PlateDistortionTest, ErrorsAreInTheDocumentedRanges) {
  // README.md, default κ: centimetres 50–100 mm above the plate, millimetres at 200–300 mm.
  const Rigid3 pose = MidVolumeSensor();
  const PoseError low = ErrorOf(pose, SceneWithPlateBelow(pose.translation(), 100.0));
  EXPECT_GT(low.position_mm, 10.0);
  EXPECT_LT(low.position_mm, 40.0);
  const PoseError high = ErrorOf(pose, SceneWithPlateBelow(pose.translation(), 300.0));
  EXPECT_GT(high.position_mm, 1.0);
  EXPECT_LT(high.position_mm, 5.0);
  EXPECT_GT(DegFromRad(high.rotation_rad), 0.2);
}

TEST(PlateDistortionTest, StaticErrorsAreSmoothOverTheWorkingVolume) {
  // A static distortion is what field calibration tables model: smooth, with neighbouring
  // points 1 mm apart differing by a small fraction of the error itself.
  const Rigid3 start = MidVolumeSensor();
  const auto scene = SceneWithPlateBelow(Eigen::Vector3d::Zero(), 200.0);
  PoseError previous = ErrorOf(start, scene);
  for (int step = 1; step <= 50; ++step) {
    Rigid3 pose = start;
    pose.translation() += step * Eigen::Vector3d(1.0, 1.0, 1.0);
    const PoseError error = ErrorOf(pose, scene);
    EXPECT_LT((error.translation_mm - previous.translation_mm).norm(), 0.05 * previous.position_mm);
    previous = error;
  }
}

}  // namespace
}  // namespace emtrust
