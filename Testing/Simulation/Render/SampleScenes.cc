#include "SampleScenes.h"

#include <Eigen/Geometry>

namespace emtrust::testing {

ToolCylinder SampleTip() {
  ToolCylinder tip;
  tip.base_mm = Eigen::Vector3d(100.0, 35.0, 100.0);
  tip.direction = Eigen::Vector3d(-1.0, -0.35, -0.15).normalized();
  tip.length_mm = 110.0;
  return tip;
}

ToolCylinder SamplePencil() {
  ToolCylinder pencil;
  pencil.base_mm = Eigen::Vector3d(-120.0, -97.0, 138.0);
  pencil.direction = Eigen::Vector3d(0.7, 0.55, -0.2).normalized();
  pencil.length_mm = 158.0;
  pencil.diameter_mm = 7.0;
  pencil.material = ToolMaterial::Pencil();
  return pencil;
}

MarkerSphere SampleMarker() { return MarkerSphere{Eigen::Vector3d(20.0, -10.0, 88.0)}; }

LaparoscopeScene SampleLaparoscopeScene() {
  LaparoscopeScene scene;
  scene.tip = SampleTip();
  scene.distractor = SamplePencil();
  scene.marker = SampleMarker();
  return scene;
}

UltrasoundPhantom SampleWaterTank() {
  UltrasoundPhantom phantom;
  phantom.planes.push_back({Eigen::Vector3d(32.0, 38.0, 0.0), Eigen::Vector3d::UnitY()});
  const double wires[5][2] = {{10.0, 14.0}, {21.0, 18.0}, {32.0, 12.0}, {43.0, 20.0}, {54.0, 24.0}};
  for (const auto& wire : wires) {
    phantom.wires.push_back({Eigen::Vector3d(wire[0], wire[1], 0.0), Eigen::Vector3d::UnitZ()});
  }
  phantom.targets.push_back({Eigen::Vector3d(20.0, 30.0, 0.3), 1.5});
  phantom.targets.push_back({Eigen::Vector3d(45.0, 31.0, -0.2), 1.5});
  return phantom;
}

Rigid3 SampleImageToPhantom(double tilt_deg, double lift_mm) {
  const Eigen::Vector3d centre(32.0, 24.0, 0.0);  // tilt about the image's centre
  Rigid3 pose = Rigid3::Identity();
  pose.translate(centre - Eigen::Vector3d(0.0, lift_mm, 0.0));
  pose.rotate(Eigen::AngleAxisd(RadFromDeg(tilt_deg), Eigen::Vector3d::UnitZ()));
  pose.rotate(Eigen::AngleAxisd(RadFromDeg(8.0), Eigen::Vector3d::UnitX()));
  pose.translate(-centre);
  return pose;
}

}  // namespace emtrust::testing
