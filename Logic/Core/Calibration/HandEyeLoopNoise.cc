#include "Core/Calibration/HandEyeLoopNoise.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "Core/Tracking/Distrust.h"

namespace emtrust {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Per-axis variance of an isotropic 3D error with the given RMS norm.
double PerAxisVariance(double rms) { return rms * rms / 3.0; }

}  // namespace

Vector6d LoopResidual(const HandEyeStation& station, const Rigid3& shaftToShaftBody,
                      const Rigid3& emTrackerToEmBody) {
  const Rigid3 loop = DistrustLoop(shaftToShaftBody, emTrackerToEmBody, station.shaftBodyToTracker,
                                   station.emBodyToTracker, station.shaftToEmTracker);
  const Eigen::AngleAxisd angleAxis(loop.linear());
  Vector6d residual;
  residual << loop.translation(), angleAxis.angle() * angleAxis.axis();
  return residual;
}

Matrix6d LoopCovariance(const HandEyeStation& station, const Rigid3& shaftToShaftBody,
                        const Rigid3& emTrackerToEmBody, const StationNoise& noise) {
  const Rigid3 shaftToEmBody = emTrackerToEmBody * station.shaftToEmTracker;
  // Shaft origin minus body origin, in Shaft axes: minus the body origin in Shaft coordinates.
  const Eigen::Matrix3d leverShaftBody = Skew(-shaftToShaftBody.inverse().translation());
  const Eigen::Matrix3d leverEmBody = Skew(-shaftToEmBody.inverse().translation());
  const double rotationShaftBody = PerAxisVariance(RadFromDeg(noise.shaftBody.rotation_deg));
  const double rotationEmBody = PerAxisVariance(RadFromDeg(noise.emBody.rotation_deg));
  const double position = PerAxisVariance(noise.shaftBody.position_mm) +
                          PerAxisVariance(noise.emBody.position_mm) +
                          PerAxisVariance(noise.shaftSensor.position_mm);
  const double rotation = rotationShaftBody + rotationEmBody +
                          PerAxisVariance(RadFromDeg(noise.shaftSensor.rotation_deg));
  Matrix6d covariance;
  covariance.topLeftCorner<3, 3>() =
      position * Eigen::Matrix3d::Identity() +
      rotationShaftBody * leverShaftBody * leverShaftBody.transpose() +
      rotationEmBody * leverEmBody * leverEmBody.transpose();
  covariance.topRightCorner<3, 3>() =
      -rotationShaftBody * leverShaftBody - rotationEmBody * leverEmBody;
  covariance.bottomLeftCorner<3, 3>() = covariance.topRightCorner<3, 3>().transpose();
  covariance.bottomRightCorner<3, 3>() = rotation * Eigen::Matrix3d::Identity();
  return covariance;
}

Matrix6d Whitening(const Matrix6d& covariance) {
  // Σ = L Lᵀ gives Σ⁻¹ = L⁻ᵀ L⁻¹, so W = L⁻¹.
  const Eigen::LLT<Matrix6d> cholesky(covariance);
  return cholesky.matrixL().solve(Matrix6d::Identity());
}

}  // namespace emtrust
