#include "Simulation/EmField/PoseSolver.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "Simulation/EmField/DipoleField.h"

namespace emtrust {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector9d = Eigen::Matrix<double, 9, 1>;
using Jacobian = Eigen::Matrix<double, 9, 6>;

constexpr int kMaxIterations = 50;
constexpr double kStepTolerance_mm = 1e-11;
constexpr double kStepTolerance_rad = 1e-13;

struct Estimate {
  Eigen::Matrix3d rotation;  // sensor axes to EmTracker axes
  Eigen::Vector3d position_mm;
};

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Residual vec(Rᵀ K(t) − F) / ‖F‖ and its Jacobian for the update t ← t + δt,
// R ← R exp([δθ]×). Column j of the model is f_j = Rᵀ K(t) e_j, so
//   ∂f_j/∂t = Rᵀ ∂(K(t) e_j)/∂t   (DipoleFieldJacobian), and since
//   (R exp([δθ]×))ᵀ ≈ (I − [δθ]×) Rᵀ,  f_j changes by −δθ × f_j = [f_j]× δθ.
// Dividing by the constant ‖F‖ does not move the minimum; it keeps the numbers near one.
void Linearize(const Estimate& estimate, const Eigen::Matrix3d& measured, double scale,
               Vector9d* residual, Jacobian* jacobian) {
  const Eigen::Matrix3d rT = estimate.rotation.transpose();
  const Eigen::Matrix3d model = rT * DipoleKernel(estimate.position_mm);
  for (int j = 0; j < 3; ++j) {
    residual->segment<3>(3 * j) = scale * (model.col(j) - measured.col(j));
    if (jacobian == nullptr) continue;
    jacobian->block<3, 3>(3 * j, 0) =
        scale * rT * DipoleFieldJacobian(Eigen::Vector3d::Unit(j), estimate.position_mm);
    jacobian->block<3, 3>(3 * j, 3) = scale * Skew(model.col(j));
  }
}

Estimate Updated(const Estimate& estimate, const Vector6d& step) {
  const Eigen::Vector3d rotationStep = step.tail<3>();
  const double angle_rad = rotationStep.norm();
  Estimate updated = estimate;
  updated.position_mm += step.head<3>();
  if (angle_rad > 0.0) {
    updated.rotation =
        estimate.rotation * Eigen::AngleAxisd(angle_rad, rotationStep / angle_rad).matrix();
  }
  return updated;
}

double Cost(const Estimate& estimate, const Eigen::Matrix3d& measured, double scale) {
  Vector9d residual;
  Linearize(estimate, measured, scale, &residual, nullptr);
  return residual.squaredNorm();
}

// Levenberg–Marquardt with Marquardt's diagonal scaling (positions in mm and angles in rad
// differ in scale by the distance). From a guess within centimetres and tens of degrees the
// Gauss–Newton steps are accepted at once and converge quadratically.
Estimate Minimize(Estimate estimate, const Eigen::Matrix3d& measured, double scale, PoseFit* fit) {
  double lambda = 1e-6;
  Vector9d residual;
  Jacobian jacobian;
  for (fit->iterations = 1; fit->iterations <= kMaxIterations; ++fit->iterations) {
    Linearize(estimate, measured, scale, &residual, &jacobian);
    const double cost = residual.squaredNorm();
    const Matrix6d normal = jacobian.transpose() * jacobian;
    const Vector6d gradient = jacobian.transpose() * residual;
    for (; lambda < 1e12; lambda *= 10.0) {
      Matrix6d damped = normal;
      damped.diagonal() *= 1.0 + lambda;
      const Vector6d step = -damped.ldlt().solve(gradient);
      const Estimate candidate = Updated(estimate, step);
      if (Cost(candidate, measured, scale) <= cost) {
        estimate = candidate;
        lambda = std::max(lambda * 0.1, 1e-9);
        if (step.head<3>().norm() < kStepTolerance_mm &&
            step.tail<3>().norm() < kStepTolerance_rad) {
          fit->converged = true;
          return estimate;
        }
        break;
      }
    }
    if (lambda >= 1e12) {  // no step lowers the cost: at the minimum to rounding
      fit->converged = true;
      return estimate;
    }
  }
  fit->iterations = kMaxIterations;
  return estimate;
}

}  // namespace

Rigid3 SolvePose(const Eigen::Matrix3d& fieldMatrix, const Rigid3& initialGuess, PoseFit* fit) {
  PoseFit localFit;
  PoseFit& result = fit != nullptr ? *fit : localFit;
  result = PoseFit{};
  const double norm = fieldMatrix.norm();
  const double scale = norm > 0.0 ? 1.0 / norm : 1.0;
  Estimate estimate{initialGuess.linear(), initialGuess.translation()};
  estimate = Minimize(estimate, fieldMatrix, scale, &result);
  // K(−t) = K(t): the mirrored position fits exactly as well with the same rotation.
  if (estimate.position_mm.x() < 0.0) estimate.position_mm = -estimate.position_mm;
  result.relativeResidual = std::sqrt(Cost(estimate, fieldMatrix, scale));

  Rigid3 pose = Rigid3::Identity();
  // Products of exact rotations drift from orthonormality by rounding only; remove even that.
  pose.linear() = Eigen::Quaterniond(estimate.rotation).normalized().toRotationMatrix();
  pose.translation() = estimate.position_mm;
  return pose;
}

}  // namespace emtrust
