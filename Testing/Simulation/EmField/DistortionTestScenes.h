#pragma once

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/EmField/EmFieldScene.h"
#include "Simulation/EmField/MeasuredPose.h"
#include "Support/PoseMatchers.h"

namespace emtrust::testing {

// A sensor in the middle of the working volume, tilted so that no axis lines up with the
// transmitter's (aligned axes hide errors in symmetric components).
inline Rigid3 MidVolumeSensor() {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  pose.translation() = Eigen::Vector3d(280.0, 40.0, -30.0);
  return pose;
}

// A 200 mm rod along y whose axis passes `distance_mm` from `position_mm` in direction
// `offsetDirection` (unit, orthogonal to y); its nearest point to the position is mid-length.
inline Rod RodPassing(const Eigen::Vector3d& position_mm, double distance_mm,
                      const Eigen::Vector3d& offsetDirection = Eigen::Vector3d::UnitZ()) {
  Rod rod;
  const Eigen::Vector3d nearest_mm = position_mm + distance_mm * offsetDirection;
  rod.start_mm = nearest_mm - Eigen::Vector3d(0.0, 100.0, 0.0);
  rod.end_mm = nearest_mm + Eigen::Vector3d(0.0, 100.0, 0.0);
  return rod;
}

inline EmFieldScene SceneWithRod(const Rod& rod) {
  EmFieldScene scene;
  scene.rods.push_back(rod);
  return scene;
}

// A plate parallel to the xy plane, `height_mm` below `position_mm`.
inline EmFieldScene SceneWithPlateBelow(const Eigen::Vector3d& position_mm, double height_mm) {
  EmFieldScene scene;
  Plate plate;
  plate.point_mm = position_mm - Eigen::Vector3d(0.0, 0.0, height_mm);
  scene.plate = plate;
  return scene;
}

// Measured minus true: the translation error (mm, EmTracker frame) and the rotation error.
struct PoseError {
  Eigen::Vector3d translation_mm;
  double position_mm;
  double rotation_rad;
};

inline PoseError ErrorOf(const Rigid3& pose, const EmFieldScene& scene) {
  const Rigid3 measured = MeasuredPose(pose, scene);
  const Eigen::Vector3d delta_mm = measured.translation() - pose.translation();
  return {delta_mm, delta_mm.norm(), RotationDistance_rad(measured, pose)};
}

}  // namespace emtrust::testing
