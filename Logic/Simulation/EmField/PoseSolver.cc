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
// With metal the minimum is flat along some directions and rounding moves the step by ~1e-8 mm;
// without, the convergence is quadratic and the last step taken leaves ~1e-14 mm.
constexpr double kStepTolerance_mm = 1e-7;
constexpr double kStepTolerance_rad = 1e-9;
constexpr double kMinLambda = 1e-9;
constexpr double kConvergenceLambda = 1e-3;
constexpr double kMaxLambda = 1e12;
// With metal the cost stays finite at the minimum, and steps of ~1e-6 mm change it by less than
// its rounding; a cost equal to rounding is progress, or the last steps could never be taken.
constexpr double kCostRounding = 1e-12;

// The free-space field matrix has ‖K(t)‖ = √6 / |t|³ (Frobenius; K's eigenvalues are 2, −1, −1
// over |t|³), so the measured norm fixes the range to within what the metal changes it. Steps
// leaving a generous band around it are rejected: they mean the sensor is inside the metal
// (residual comparable to the field), and the solver must not run away to infinity, where the
// model field vanishes and the cost levels off.
constexpr double kRangeBandFactor = 2.0;

struct Problem {
  Eigen::Matrix3d measured;
  double scale;  // 1 / ‖measured‖
  double minRange_mm;
  double maxRange_mm;
};

Problem MakeProblem(const Eigen::Matrix3d& measured) {
  const double norm = measured.norm();
  const double range_mm = std::cbrt(std::sqrt(6.0) / norm);
  return {measured, 1.0 / norm, range_mm / kRangeBandFactor, range_mm * kRangeBandFactor};
}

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
void Linearize(const Estimate& estimate, const Problem& problem, Vector9d* residual,
               Jacobian* jacobian) {
  const double scale = problem.scale;
  const Eigen::Matrix3d rT = estimate.rotation.transpose();
  const Eigen::Matrix3d model = rT * DipoleKernel(estimate.position_mm);
  for (int j = 0; j < 3; ++j) {
    residual->segment<3>(3 * j) = scale * (model.col(j) - problem.measured.col(j));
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

double Cost(const Estimate& estimate, const Problem& problem) {
  Vector9d residual;
  Linearize(estimate, problem, &residual, nullptr);
  return residual.squaredNorm();
}

bool InRange(const Estimate& estimate, const Problem& problem) {
  const double range_mm = estimate.position_mm.norm();  // NaN fails both comparisons
  return range_mm >= problem.minRange_mm && range_mm <= problem.maxRange_mm;
}

enum class StepResult { kTaken, kConverged, kNoDescent };

// One Levenberg–Marquardt step with Marquardt's diagonal scaling (positions in mm and angles in
// rad differ in scale by the distance): the first λ, growing tenfold, whose step does not raise
// the cost (to rounding). A nearly undamped step below the tolerances ends the search without a
// cost check: at that size rounding, not the model, decides which cost is lower.
StepResult TakeStep(Estimate* estimate, const Problem& problem, double* lambda) {
  Vector9d residual;
  Jacobian jacobian;
  Linearize(*estimate, problem, &residual, &jacobian);
  const double cost = residual.squaredNorm();
  const Matrix6d normal = jacobian.transpose() * jacobian;
  const Vector6d gradient = jacobian.transpose() * residual;
  for (; *lambda < kMaxLambda; *lambda *= 10.0) {
    Matrix6d damped = normal;
    damped.diagonal() *= 1.0 + *lambda;
    const Vector6d step = -damped.ldlt().solve(gradient);
    const Estimate candidate = Updated(*estimate, step);
    if (*lambda <= kConvergenceLambda && step.head<3>().norm() < kStepTolerance_mm &&
        step.tail<3>().norm() < kStepTolerance_rad) {
      *estimate = candidate;
      return StepResult::kConverged;
    }
    if (InRange(candidate, problem) && Cost(candidate, problem) <= cost * (1.0 + kCostRounding)) {
      *estimate = candidate;
      *lambda = std::max(*lambda * 0.1, kMinLambda);
      return StepResult::kTaken;
    }
  }
  return StepResult::kNoDescent;
}

// From a guess within centimetres and tens of degrees the Gauss–Newton steps are accepted at
// once; they converge quadratically without metal (zero residual) and linearly, fast, with it.
// Converged only by a small undamped step: no descent at any damping means the iteration is stuck
// at the range band or on rounding far from a minimum.
Estimate Minimize(Estimate estimate, const Problem& problem, PoseFit* fit) {
  double lambda = kMinLambda;
  for (fit->iterations = 1; fit->iterations <= kMaxIterations; ++fit->iterations) {
    const StepResult result = TakeStep(&estimate, problem, &lambda);
    if (result != StepResult::kTaken) {
      fit->converged = result == StepResult::kConverged;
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
  Estimate estimate{initialGuess.linear(), initialGuess.translation()};
  if (!(fieldMatrix.norm() > 0.0) || !fieldMatrix.allFinite()) return initialGuess;  // no signal
  const Problem problem = MakeProblem(fieldMatrix);
  estimate = Minimize(estimate, problem, &result);
  // K(−t) = K(t): the mirrored position fits exactly as well with the same rotation.
  if (estimate.position_mm.x() < 0.0) estimate.position_mm = -estimate.position_mm;
  result.relativeResidual = std::sqrt(Cost(estimate, problem));

  Rigid3 pose = Rigid3::Identity();
  // Products of exact rotations drift from orthonormality by rounding only; remove even that.
  pose.linear() = Eigen::Quaterniond(estimate.rotation).normalized().toRotationMatrix();
  pose.translation() = estimate.position_mm;
  return pose;
}

}  // namespace emtrust
