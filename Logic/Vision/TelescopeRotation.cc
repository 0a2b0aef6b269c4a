#include "Vision/TelescopeRotation.h"

namespace emtrust {

double TelescopeAngle_rad(const TelescopeCalibration& calibration,
                          const Rigid3& telescopeToLapBody) {
  const Eigen::AngleAxisd turn(
      (telescopeToLapBody * calibration.telescopeToLapBody.inverse()).linear());
  const Eigen::Vector3d viewing = calibration.cameraToLapBody.linear().col(2);
  return turn.axis().dot(viewing) >= 0.0 ? turn.angle() : -turn.angle();
}

Rigid3 CameraToLapBodyAt(const TelescopeCalibration& calibration,
                         const Rigid3& telescopeToLapBody) {
  const Rigid3 turn = telescopeToLapBody * calibration.telescopeToLapBody.inverse();
  Rigid3 counterTurn = Rigid3::Identity();
  counterTurn.linear() = Eigen::AngleAxisd(-TelescopeAngle_rad(calibration, telescopeToLapBody),
                                           Eigen::Vector3d::UnitZ())
                             .toRotationMatrix();
  return turn * calibration.cameraToLapBody * counterTurn;
}

}  // namespace emtrust
