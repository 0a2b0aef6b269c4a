#include "Simulation/World/Laparoscope.h"

namespace emtrust::world {

Rigid3 TelescopeTurn(const LaparoscopeGeometry& lap, double angle_rad) {
  Rigid3 turn = Rigid3::Identity();
  turn.linear() = Eigen::AngleAxisd(angle_rad, lap.telescopeAxis.normalized()).toRotationMatrix();
  turn.translation() = lap.telescopeAxisPoint_mm - turn.linear() * lap.telescopeAxisPoint_mm;
  return turn;
}

Rigid3 TelescopeToLapBody(const LaparoscopeGeometry& lap, double angle_rad) {
  return TelescopeTurn(lap, angle_rad) * lap.telescopeToLapBody;
}

Rigid3 CameraToLapBody(const LaparoscopeGeometry& lap, double angle_rad) {
  Rigid3 counterTurn = Rigid3::Identity();
  counterTurn.linear() = Eigen::AngleAxisd(-angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return TelescopeTurn(lap, angle_rad) * lap.cameraToLapBody * counterTurn;
}

Rigid3 LapBodyLookingAt(const LaparoscopeGeometry& lap, double telescope_rad,
                        const Eigen::Vector3d& eye_mm, const Eigen::Vector3d& target_mm,
                        const Eigen::Vector3d& up) {
  // OpenCV camera axes: z forward, y down in the image, x to the right.
  const Eigen::Vector3d z = (target_mm - eye_mm).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Rigid3 cameraToTracker = Rigid3::Identity();
  cameraToTracker.linear().col(0) = x;
  cameraToTracker.linear().col(1) = y;
  cameraToTracker.linear().col(2) = z;
  cameraToTracker.translation() = eye_mm;
  return cameraToTracker * CameraToLapBody(lap, telescope_rad).inverse();
}

}  // namespace emtrust::world
