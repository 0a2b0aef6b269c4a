#include "Core/Calibration/HandEyeRefinement.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include "Core/Calibration/HandEyeCeresLoop.h"
#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

// Residual of one station: W · (t_δ; θ_δ) for the loop of eq. 1 (handeye_internal::Loop). W is
// the station's whitening (HandEyeLoopNoise.h): with Wᵀ W = Σ⁻¹ for the first-order covariance
// Σ of (t_δ; θ_δ) under the trackers' noise, ½ Σᵢ ‖rᵢ‖² is the negative log-likelihood, so its
// minimiser is the maximum-likelihood X and Y. In words: mm are divided by the loop's
// translational σ (≈ 1.6 mm with the paper's figures: EM 1.4 mm, two optical bodies of 0.4 mm
// and their rotation noise over the lever arms) and radians by its rotational σ (≈ 0.53°: EM
// 0.5°, two optical bodies of 0.12°), lever-arm correlations included.
struct LoopCostFunctor {
  template <typename T>
  bool operator()(const T* xRotation, const T* xTranslation, const T* yRotation,
                  const T* yTranslation, T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Eigen::Quaternion<T>> rX(xRotation), rY(yRotation);
    const Eigen::Map<const Vector3> tX(xTranslation), tY(yTranslation);
    Eigen::Map<Eigen::Matrix<T, 6, 1>> whitened(residual);
    whitened = whitening.cast<T>() *
               handeye_internal::Loop<T>(pRotation.cast<T>(), pTranslation.cast<T>(), rX, tX, rY,
                                         tY, bInverseRotation, bInverseTranslation);
    return true;
  }

  Eigen::Quaterniond pRotation;
  Eigen::Vector3d pTranslation;
  Eigen::Quaterniond bInverseRotation;
  Eigen::Vector3d bInverseTranslation;
  Matrix6d whitening;
};

ceres::CostFunction* MakeLoopCost(const HandEyeStation& station, const Matrix6d& whitening) {
  const Rigid3 p = ShaftBodyToEmBody(station);
  const Rigid3 bInverse = station.shaftToEmTracker.inverse();
  return new ceres::AutoDiffCostFunction<LoopCostFunctor, 6, 4, 3, 4, 3>(new LoopCostFunctor{
      Eigen::Quaterniond(p.linear()), p.translation(), Eigen::Quaterniond(bInverse.linear()),
      bInverse.translation(), whitening});
}

}  // namespace

std::vector<Matrix6d> LoopWhitenings(const std::vector<HandEyeStation>& stations,
                                     const Rigid3& shaftToShaftBody,
                                     const Rigid3& emTrackerToEmBody, const StationNoise& noise) {
  std::vector<Matrix6d> whitenings;
  whitenings.reserve(stations.size());
  for (const HandEyeStation& station : stations) {
    whitenings.push_back(
        Whitening(LoopCovariance(station, shaftToShaftBody, emTrackerToEmBody, noise)));
  }
  return whitenings;
}

double LoopCost(const std::vector<HandEyeStation>& stations, const Rigid3& shaftToShaftBody,
                const Rigid3& emTrackerToEmBody, const std::vector<Matrix6d>& whitenings) {
  double cost = 0.0;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    cost += 0.5 * (whitenings[i] * LoopResidual(stations[i], shaftToShaftBody, emTrackerToEmBody))
                      .squaredNorm();
  }
  return cost;
}

HandEyeRefinement RefineHandEye(const std::vector<HandEyeStation>& stations,
                                const Rigid3& shaftToShaftBody, const Rigid3& emTrackerToEmBody,
                                const HandEyeRefinementOptions& options) {
  if (stations.empty()) throw InputError("hand-eye refinement", "stations", "at least 1", "0");
  const std::vector<Matrix6d> whitenings =
      LoopWhitenings(stations, shaftToShaftBody, emTrackerToEmBody, options.noise);
  handeye_internal::PoseParameters x(shaftToShaftBody), y(emTrackerToEmBody);
  ceres::Problem problem;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    problem.AddResidualBlock(MakeLoopCost(stations[i], whitenings[i]), nullptr,
                             x.rotation.coeffs().data(), x.translation.data(),
                             y.rotation.coeffs().data(), y.translation.data());
  }
  problem.SetManifold(x.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  problem.SetManifold(y.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);

  HandEyeRefinement result;
  handeye_internal::SolveInto(&problem, options.maxIterations, &result);
  result.shaftToShaftBody = x.ToRigid();
  result.emTrackerToEmBody = y.ToRigid();
  return result;
}

}  // namespace emtrust
