#include "Simulation/World/ScenarioGeometry.h"

#include "Simulation/World/Laparoscope.h"

namespace emtrust::world {

Eigen::Matrix3d ReferenceShaftRotation() {
  return Eigen::AngleAxisd(-kPi / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Rigid3 RandomShaftPose(Random& random, const WorldConfig& config, double maxRotation_rad) {
  // The tip reaches about 50 mm towards the transmitter (−x) from the shaft sensor.
  const Eigen::Vector3d low = config.volume.min_mm + Eigen::Vector3d(70.0, 40.0, 40.0);
  const Eigen::Vector3d high = config.volume.max_mm - Eigen::Vector3d(10.0, 40.0, 40.0);
  Rigid3 pose = Rigid3::Identity();
  pose.translation() = UniformIn(random, low, high);
  const Eigen::Vector3d axis = RandomDirection(random);
  const double angle = Uniform(random, 0.0, maxRotation_rad);
  pose.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * ReferenceShaftRotation();
  return pose;
}

Eigen::Vector3d SensorMidpoint(const WorldConfig& config, const SceneState& scene) {
  const Rigid3 tip = scene.shaftToEmTracker * TipToShaft(config.transducer, scene.steering);
  return 0.5 * (tip.translation() + scene.shaftToEmTracker.translation());
}

Rod RodNear(const WorldConfig& config, const Eigen::Vector3d& point_mm,
            const Eigen::Vector3d& shaftAxis, const Eigen::Vector3d& towards, double distance_mm,
            double angle_rad) {
  const Eigen::Vector3d axis = shaftAxis.normalized();
  Eigen::Vector3d side = towards - axis * axis.dot(towards);
  if (side.norm() < 1e-6) side = axis.unitOrthogonal();
  side.normalize();
  const Eigen::Vector3d direction = Eigen::AngleAxisd(angle_rad, side) * axis;
  const Eigen::Vector3d centre = point_mm + distance_mm * side;
  Rod rod;
  rod.start_mm = centre - 0.5 * config.rod.length_mm * direction;
  rod.end_mm = centre + 0.5 * config.rod.length_mm * direction;
  rod.diameter_mm = config.rod.diameter_mm;
  rod.polarizability_mm3 = config.rod.polarizability_mm3;
  return rod;
}

Rigid3 LaparoscopeAt(const WorldConfig& config, const SceneState& scene,
                     const Eigen::Vector3d& direction, double distance_mm) {
  const Rigid3 emTrackerToTracker = config.EmTrackerToTracker();
  const Rigid3 tip = scene.shaftToEmTracker * TipToShaft(config.transducer, scene.steering);
  const Eigen::Vector3d target = emTrackerToTracker * tip.translation();
  const Eigen::Vector3d eye =
      emTrackerToTracker * (tip.translation() + distance_mm * direction.normalized());
  const Eigen::Vector3d up = emTrackerToTracker.linear() * Eigen::Vector3d::UnitX();
  return LapBodyLookingAt(config.laparoscope, scene.telescope_rad, eye, target, up);
}

}  // namespace emtrust::world
