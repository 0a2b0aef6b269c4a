#include "Simulation/Live/OverlayPhantom.h"

namespace emtrust::world {

UltrasoundPhantom OverlayPhantom(const World& world) {
  const WorldTruth start = world.Truth(0.0);
  const UltrasoundGeometry& us = world.config().ultrasound;
  const Rigid3 imageToEmTracker = start.tipToEmTracker * us.imageToTipRigid;
  const Eigen::Matrix3d axes = imageToEmTracker.linear();
  const double width_mm = us.width_px * us.pixelSpacing_mm.x();
  const double depth_mm = us.height_px * us.pixelSpacing_mm.y();
  auto at = [&](double across, double deep) {
    return imageToEmTracker * Eigen::Vector3d(across * width_mm, deep * depth_mm, 0.0);
  };
  UltrasoundPhantom phantom;
  const double tilt_rad = RadFromDeg(35.0);
  const Eigen::Vector3d wireDirection =
      (std::cos(tilt_rad) * axes.col(2) + std::sin(tilt_rad) * axes.col(0)).normalized();
  phantom.wires.push_back({at(0.25, 0.2), wireDirection});
  phantom.wires.push_back({at(0.5, 0.3), wireDirection});
  phantom.wires.push_back({at(0.75, 0.4), wireDirection});
  phantom.planes.push_back({at(0.5, 0.8), -axes.col(1)});
  return phantom;
}

}  // namespace emtrust::world
