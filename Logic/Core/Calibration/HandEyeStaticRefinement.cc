#include "Core/Calibration/HandEyeStaticRefinement.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <cmath>
#include <string>

#include "Core/Calibration/HandEyeCeresLoop.h"
#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

using handeye_internal::PoseParameters;

// One station's loop with the static E: P = E⁻¹ · ShaftBodyToTracker_i, so R_P = R_Eᵀ R_S and
// p = R_Eᵀ (t_S − t_E); the rest is the loop of eq. 1, whitened.
struct StaticLoopFunctor {
  template <typename T>
  bool operator()(const T* xRotation, const T* xTranslation, const T* yRotation,
                  const T* yTranslation, const T* eRotation, const T* eTranslation,
                  T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Eigen::Quaternion<T>> rX(xRotation), rY(yRotation), rE(eRotation);
    const Eigen::Map<const Vector3> tX(xTranslation), tY(yTranslation), tE(eTranslation);
    const Eigen::Quaternion<T> eInverse = rE.conjugate();
    const Eigen::Quaternion<T> rP = eInverse * sRotation.cast<T>();
    const Vector3 tP = eInverse * (sTranslation.cast<T>() - tE);
    Eigen::Map<Eigen::Matrix<T, 6, 1>> whitened(residual);
    whitened =
        whitening.cast<T>() *
        handeye_internal::Loop<T>(rP, tP, rX, tX, rY, tY, bInverseRotation, bInverseTranslation);
    return true;
  }

  Eigen::Quaterniond sRotation;  // ShaftBodyToTracker
  Eigen::Vector3d sTranslation;
  Eigen::Quaterniond bInverseRotation;
  Eigen::Vector3d bInverseTranslation;
  Matrix6d whitening;
};

// One measured E_i against E: (t_E,i − t_E) / σ_t and the rotation vector of R_Eᵀ R_E,i / σ_r,
// the optical noise model of a body (rotation error in its own axes, position additive).
struct EmBodyMeasurementFunctor {
  template <typename T>
  bool operator()(const T* eRotation, const T* eTranslation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rE(eRotation);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tE(eTranslation);
    const Eigen::Quaternion<T> rDelta = rE.conjugate() * measuredRotation.cast<T>();
    const T wxyz[4] = {rDelta.w(), rDelta.x(), rDelta.y(), rDelta.z()};
    ceres::QuaternionToAngleAxis(wxyz, residual + 3);
    for (int k = 0; k < 3; ++k) {
      residual[k] = (T(measuredTranslation[k]) - tE[k]) / sigmaPosition_mm;
      residual[k + 3] /= sigmaRotation_rad;
    }
    return true;
  }

  Eigen::Quaterniond measuredRotation;
  Eigen::Vector3d measuredTranslation;
  double sigmaPosition_mm;
  double sigmaRotation_rad;
};

ceres::CostFunction* MakeStaticLoopCost(const HandEyeStation& station, const Matrix6d& whitening) {
  const Rigid3 bInverse = station.shaftToEmTracker.inverse();
  return new ceres::AutoDiffCostFunction<StaticLoopFunctor, 6, 4, 3, 4, 3, 4, 3>(
      new StaticLoopFunctor{Eigen::Quaterniond(station.shaftBodyToTracker.linear()),
                            station.shaftBodyToTracker.translation(),
                            Eigen::Quaterniond(bInverse.linear()), bInverse.translation(),
                            whitening});
}

ceres::CostFunction* MakeEmBodyCost(const HandEyeStation& station, const TrackerNoise& noise) {
  // Per-axis σ of an isotropic 3D error with the stated RMS norm.
  const double sqrt3 = std::sqrt(3.0);
  return new ceres::AutoDiffCostFunction<EmBodyMeasurementFunctor, 6, 4, 3>(
      new EmBodyMeasurementFunctor{Eigen::Quaterniond(station.emBodyToTracker.linear()),
                                   station.emBodyToTracker.translation(), noise.position_mm / sqrt3,
                                   RadFromDeg(noise.rotation_deg) / sqrt3});
}

void CheckInput(const std::vector<HandEyeStation>& stations, const TrackerNoise& emBody) {
  const char* what = "static-transmitter hand-eye refinement";
  if (stations.empty()) throw InputError(what, "stations", "at least 1", "0");
  if (!(emBody.position_mm > 0.0 && emBody.rotation_deg > 0.0)) {
    throw InputError(
        what, "noise.emBody", "a positive position and rotation RMS",
        std::to_string(emBody.position_mm) + " mm, " + std::to_string(emBody.rotation_deg) + "°");
  }
}

}  // namespace

HandEyeRefinement RefineHandEyeStaticTransmitter(const std::vector<HandEyeStation>& stations,
                                                 const Rigid3& shaftToShaftBody,
                                                 const Rigid3& emTrackerToEmBody,
                                                 const Rigid3& emBodyToTracker,
                                                 const HandEyeRefinementOptions& options) {
  CheckInput(stations, options.noise.emBody);
  const std::vector<Matrix6d> whitenings = LoopWhitenings(
      stations, shaftToShaftBody, emTrackerToEmBody, WithStaticEmBody(options.noise));
  PoseParameters x(shaftToShaftBody), y(emTrackerToEmBody), e(emBodyToTracker);
  ceres::Problem problem;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    problem.AddResidualBlock(MakeStaticLoopCost(stations[i], whitenings[i]), nullptr,
                             x.rotation.coeffs().data(), x.translation.data(),
                             y.rotation.coeffs().data(), y.translation.data(),
                             e.rotation.coeffs().data(), e.translation.data());
    problem.AddResidualBlock(MakeEmBodyCost(stations[i], options.noise.emBody), nullptr,
                             e.rotation.coeffs().data(), e.translation.data());
  }
  for (PoseParameters* pose : {&x, &y, &e}) {
    problem.SetManifold(pose->rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  HandEyeRefinement result;
  handeye_internal::SolveInto(&problem, options.maxIterations, &result);
  result.shaftToShaftBody = x.ToRigid();
  result.emTrackerToEmBody = y.ToRigid();
  result.emBodyToTracker = e.ToRigid();
  return result;
}

}  // namespace emtrust
