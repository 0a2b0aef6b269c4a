#include "Simulation/World/WorldConfig.h"

#include <utility>

namespace emtrust::world {
namespace {

Rigid3 Pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_mm) {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = rotation;
  pose.translation() = translation_mm;
  return pose;
}

Eigen::Matrix3d Rows(double a, double b, double c, double d, double e, double f, double g, double h,
                     double i) {
  Eigen::Matrix3d m;
  m << a, b, c, d, e, f, g, h, i;
  return m;
}

constexpr std::pair<TipShape, const char*> kTipShapeNames[] = {
    {TipShape::kArc, "arc"}, {TipShape::kHinge, "hinge"}, {TipShape::kTwoSections, "two-sections"}};

}  // namespace

const char* ToString(TipShape shape) {
  for (const auto& [value, name] : kTipShapeNames)
    if (value == shape) return name;
  return "arc";
}

bool ParseTipShape(const std::string& text, TipShape* shape) {
  for (const auto& [value, name] : kTipShapeNames) {
    if (text == name) {
      *shape = value;
      return true;
    }
  }
  return false;
}

Eigen::Matrix4d UltrasoundGeometry::ImageToTip() const {
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  scale(0, 0) = pixelSpacing_mm.x();
  scale(1, 1) = pixelSpacing_mm.y();
  return imageToTipRigid.matrix() * scale;
}

// Rotations with short decimal entries (3-4-5 and their products) so that the configuration
// file states them exactly.
WorldConfig DefaultWorldConfig() {
  WorldConfig config;
  config.emBodyToTracker =
      Pose(Rows(1, 0, 0, 0, 0.8, -0.6, 0, 0.6, 0.8), Eigen::Vector3d(150.0, -80.0, -1200.0));
  config.shaftToShaftBody = Pose(Rows(0.36, 0.48, -0.8, -0.8, 0.6, 0, 0.48, 0.64, 0.6),
                                 Eigen::Vector3d(12.0, -35.0, 240.0));
  config.emTrackerToEmBody =
      Pose(Rows(0.6, 0, 0.8, 0, 1, 0, -0.8, 0, 0.6), Eigen::Vector3d(-40.0, 25.0, 60.0));

  // Both sensors on the transducer's surface (radius 5 mm plus the 0.85 mm sensor tubing),
  // as close to the bending section as they can sit: the shaft sensor 10 mm before it, the tip
  // sensor 8 mm after it.
  TransducerGeometry& transducer = config.transducer;
  transducer.shaftToBendBase = Pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-5.85, 0, -10));
  transducer.tipToBendEnd = Pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-5.85, 0, 8));
  transducer.tipToTipBody = Pose(Rows(0, -1, 0, 1, 0, 0, 0, 0, 1), Eigen::Vector3d(10, 30, -15));

  config.plate.point_mm = Eigen::Vector3d(0.0, 0.0, -250.0);
  config.plate.normal = Eigen::Vector3d::UnitZ();

  // A 30° forward-oblique telescope 300 mm long on an axis 40 mm from the head's body; the
  // camera looks 30° off the axis, towards the body's −y side.
  LaparoscopeGeometry& lap = config.laparoscope;
  lap.telescopeAxisPoint_mm = Eigen::Vector3d(0.0, -40.0, 0.0);
  lap.cameraToLapBody =
      Pose(Eigen::AngleAxisd(RadFromDeg(30.0), Eigen::Vector3d::UnitX()).toRotationMatrix(),
           Eigen::Vector3d(0.0, -40.0, 300.0));
  lap.telescopeToLapBody = Pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 30.0, 60.0));

  // The linear array on the tip's far side from the sensor: image columns along the tip axis,
  // rows (depth) away from the array.
  UltrasoundGeometry& us = config.ultrasound;
  us.pixelSpacing_mm = Eigen::Vector2d(0.05, 0.1);
  us.imageToTipRigid = Pose(Rows(0, 1, 0, 0, 0, 1, 1, 0, 0), Eigen::Vector3d(10.85, 0.0, -10.0));
  return config;
}

}  // namespace emtrust::world
