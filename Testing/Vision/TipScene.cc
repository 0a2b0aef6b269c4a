#include "TipScene.h"

#include <Eigen/Geometry>
#include <cmath>

namespace emtrust::testing {

ToolCylinder TipView::Tool() const { return ToolMovedBy(Rigid3::Identity()); }

ToolCylinder TipView::ToolMovedBy(const Rigid3& motion) const {
  const Rigid3 pose = motion * tipToCamera;
  const Eigen::Vector3d b = pose * tipAxisBase_mm;
  const Eigen::Vector3d d = pose.linear() * tipAxisDirection;
  ToolCylinder tool;
  tool.base_mm = b - 60.0 * d;
  tool.direction = d;
  tool.length_mm = 110.0;
  return tool;
}

TipView SampleTipView() {
  TipView view;
  const Eigen::Vector3d b(44.0, 15.0, 92.0);
  const Eigen::Vector3d d = Eigen::Vector3d(-0.93, -0.33, -0.14).normalized();
  Rigid3 tipToCamera = Rigid3::Identity();
  tipToCamera.linear() = (Eigen::Quaterniond::FromTwoVectors(view.tipAxisDirection, d) *
                          Eigen::AngleAxisd(0.7, view.tipAxisDirection))
                             .toRotationMatrix();
  tipToCamera.translation() = b - tipToCamera.linear() * view.tipAxisBase_mm;
  view.tipToCamera = tipToCamera;
  view.cameraToTracker.linear() =
      Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  view.cameraToTracker.translation() = Eigen::Vector3d(-120.0, 340.0, -1510.0);
  return view;
}

Rigid3 DistortedTipToTracker(const TipView& view, const Eigen::Vector3d& rotationAxis,
                             double rotation_deg, const Eigen::Vector3d& translation_mm) {
  const Eigen::Vector3d b = view.tipToCamera * view.tipAxisBase_mm;
  Rigid3 error = Rigid3::Identity();
  error.linear() =
      Eigen::AngleAxisd(RadFromDeg(rotation_deg), rotationAxis.normalized()).toRotationMatrix();
  error.translation() = b + translation_mm - error.linear() * b;
  return view.cameraToTracker * error * view.tipToCamera;
}

AxisError AxisErrorOf(const TipView& view, const Rigid3& tipToTracker) {
  const Rigid3 measured = view.cameraToTracker.inverse() * tipToTracker;
  const Eigen::Vector3d trueBase = view.tipToCamera * view.tipAxisBase_mm;
  const Eigen::Vector3d trueDirection = view.tipToCamera.linear() * view.tipAxisDirection;
  const Eigen::Vector3d base = measured * view.tipAxisBase_mm;
  const Eigen::Vector3d direction = measured.linear() * view.tipAxisDirection;
  AxisError error;
  error.angle_deg =
      DegFromRad(std::atan2(direction.cross(trueDirection).norm(), direction.dot(trueDirection)));
  const Eigen::Vector3d offset = base - trueBase;
  const Eigen::Vector3d perpendicular = offset - offset.dot(trueDirection) * trueDirection;
  error.distance_mm = perpendicular.norm();
  // Lateral: across the axis and across the line of sight, the direction the image measures.
  const Eigen::Vector3d lateral = trueDirection.cross(trueBase).normalized();
  error.lateral_mm = std::abs(perpendicular.dot(lateral));
  return error;
}

}  // namespace emtrust::testing
