#include "Core/Calibration/HandEyeClosedForm.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

// Rotation angle in [0, π] of a (not necessarily positive-scalar) unit quaternion.
double AngleOf(const Eigen::Quaterniond& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

// Screw congruence: the scalar parts of A's and B's real quaternions equal cos(θ/2) of the
// same angle θ, so both are made non-negative. Kept motions stay clear of θ = π, where the
// scalar parts vanish and noise could flip one of them.
DualQuaternion WithNonNegativeScalar(const DualQuaternion& q) { return q.real.w() < 0.0 ? -q : q; }

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Daniilidis 1999: [a − b, [a + b]×, 0, 0; a' − b', [a' + b']×, a − b, [a + b]×]
// applied to (q; q') is zero for the vector parts a, a', b, b' of A's and B's dual quaternions
// (scalar parts of equal sign). The dual parts are divided by `scale_mm`.
using Matrix68d = Eigen::Matrix<double, 6, 8>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;

Matrix68d MotionRows(const HandEyeMotion& m, double scale_mm) {
  const Eigen::Vector3d a = m.a.real.vec(), b = m.b.real.vec();
  const Eigen::Vector3d aDual = m.a.dual.vec() / scale_mm, bDual = m.b.dual.vec() / scale_mm;
  Matrix68d rows = Matrix68d::Zero();
  rows.block<3, 1>(0, 0) = a - b;
  rows.block<3, 3>(0, 1) = Skew(a + b);
  rows.block<3, 1>(3, 0) = aDual - bDual;
  rows.block<3, 3>(3, 1) = Skew(aDual + bDual);
  rows.block<3, 1>(3, 4) = a - b;
  rows.block<3, 3>(3, 5) = Skew(a + b);
  return rows;
}

double AxisSpread_deg(const std::vector<HandEyeMotion>& motions) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const HandEyeMotion& m : motions) {
    const Eigen::Vector3d axis = m.a.real.vec().normalized();
    scatter += axis * axis.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d singular = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  return DegFromRad(std::atan2(singular(1), singular(2)));
}

// The element λ₁ v₁ + λ₂ v₂ of the null space spanned by v₁, v₂ (8-vectors (q; q')) with
// q·q' = 0 and ‖q‖ = 1. The first condition is the quadratic form λᵀ M λ = 0; of its two
// roots, the right one makes ‖q‖ largest before normalising (the other tends to the spurious
// (0; q) direction, which is in the null space of every noise-free system).
Eigen::Matrix<double, 8, 1> UnitDualQuaternionIn(const Eigen::Matrix<double, 8, 1>& v1,
                                                 const Eigen::Matrix<double, 8, 1>& v2) {
  const Eigen::Vector4d u1 = v1.head<4>(), w1 = v1.tail<4>();
  const Eigen::Vector4d u2 = v2.head<4>(), w2 = v2.tail<4>();
  Eigen::Matrix2d m, norms;
  m << u1.dot(w1), 0.5 * (u1.dot(w2) + u2.dot(w1)), 0.5 * (u1.dot(w2) + u2.dot(w1)), u2.dot(w2);
  norms << u1.dot(u1), u1.dot(u2), u1.dot(u2), u2.dot(u2);
  // In m's eigenbasis the form is μ₁c₁² + μ₂c₂² (μ₁ ≤ μ₂); its zeros are c ∝ (√μ₂, ±√−μ₁).
  // Noise can leave m barely definite: clamping then takes the nearest, doubled, root.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(m);
  const double negative = std::max(-eigen.eigenvalues()(0), 0.0);
  const double positive = std::max(eigen.eigenvalues()(1), 0.0);
  const double sum = negative + positive;
  const double c1 = sum > 0.0 ? std::sqrt(positive / sum) : 1.0;
  const double c2 = sum > 0.0 ? std::sqrt(negative / sum) : 0.0;
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double bestNorm = -1.0;
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector2d lambda =
        c1 * eigen.eigenvectors().col(0) + sign * c2 * eigen.eigenvectors().col(1);
    const double norm = lambda.dot(norms * lambda);
    if (norm > bestNorm) {
      bestNorm = norm;
      best = lambda;
    }
  }
  return (best(0) * v1 + best(1) * v2) / std::sqrt(bestNorm);
}

}  // namespace

std::vector<HandEyeMotion> StationMotions(const std::vector<HandEyeStation>& stations) {
  const std::size_t n = stations.size();
  std::vector<HandEyeMotion> motions;
  motions.reserve(n < 2 ? 0 : n * (n - 1) / 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Rigid3 pI = ShaftBodyToEmBody(stations[i]);
    for (std::size_t j = 0; j < i; ++j) {
      const Rigid3 a = ShaftBodyToEmBody(stations[j]).inverse() * pI;
      const Rigid3 b = stations[j].shaftToEmTracker.inverse() * stations[i].shaftToEmTracker;
      motions.push_back({DualQuaternion::FromRigid(a), DualQuaternion::FromRigid(b)});
    }
  }
  return motions;
}

namespace {

DualQuaternion Normalized(const DualQuaternion& q) {
  const double norm = q.real.norm();
  DualQuaternion result;
  result.real = Eigen::Quaterniond(q.real.coeffs() / norm);
  result.dual = Eigen::Quaterniond(q.dual.coeffs() / norm);
  return WithNonNegativeScalar(result);
}

// Keeps the motions whose rotations, in both A and B, lie within the options' range, and
// counts the others into `solution`.
std::vector<HandEyeMotion> UsableMotions(const std::vector<HandEyeMotion>& motions,
                                         const DaniilidisOptions& options,
                                         AxEqualsXbSolution* solution) {
  const double min_rad = RadFromDeg(options.minMotionAngle_deg);
  const double max_rad = RadFromDeg(options.maxMotionAngle_deg);
  std::vector<HandEyeMotion> usable;
  usable.reserve(motions.size());
  for (const HandEyeMotion& motion : motions) {
    const HandEyeMotion m{Normalized(motion.a), Normalized(motion.b)};
    const double angleA = AngleOf(m.a.real), angleB = AngleOf(m.b.real);
    if (std::min(angleA, angleB) < min_rad) {
      ++solution->motionsDroppedNearZero;
    } else if (std::max(angleA, angleB) > max_rad) {
      ++solution->motionsDroppedNearHalfTurn;
    } else {
      usable.push_back(m);
    }
  }
  solution->motionsUsed = static_cast<int>(usable.size());
  return usable;
}

// RMS translation of the motions (‖t‖ = 2‖d‖ for a unit dual quaternion), or 1 when they
// do not translate at all.
double TranslationScale_mm(const std::vector<HandEyeMotion>& motions) {
  double sum_mm2 = 0.0;
  for (const HandEyeMotion& m : motions)
    sum_mm2 += 4.0 * (m.a.dual.squaredNorm() + m.b.dual.squaredNorm());
  const double rms_mm = std::sqrt(sum_mm2 / (2.0 * motions.size()));
  return rms_mm > 0.0 ? rms_mm : 1.0;
}

void RequireSolvable(const AxEqualsXbSolution& solution, const DaniilidisOptions& options) {
  std::ostringstream range, got;
  if (solution.motionsUsed < 2) {
    range << "at least 2 motions rotating between " << options.minMotionAngle_deg << "° and "
          << options.maxMotionAngle_deg << "°";
    got << solution.motionsUsed << " (" << solution.motionsDroppedNearZero << " dropped near 0°, "
        << solution.motionsDroppedNearHalfTurn << " near 180°)";
    throw InputError("hand-eye calibration", "motions", range.str(), got.str());
  }
  if (solution.axisSpread_deg < options.minAxisSpread_deg) {
    range << "rotation axes spread by at least " << options.minAxisSpread_deg
          << "° (rotate the transducer about different axes)";
    got << solution.axisSpread_deg << "° over " << solution.motionsUsed << " motions";
    throw InputError("hand-eye calibration", "motion axes", range.str(), got.str());
  }
}

}  // namespace

AxEqualsXbSolution SolveAxEqualsXbDaniilidis(const std::vector<HandEyeMotion>& motions,
                                             const DaniilidisOptions& options) {
  AxEqualsXbSolution solution;
  const std::vector<HandEyeMotion> usable = UsableMotions(motions, options, &solution);
  if (!usable.empty()) solution.axisSpread_deg = AxisSpread_deg(usable);
  RequireSolvable(solution, options);

  // The equations are homogeneous in the translations, so scaling them all by 1/L scales X's
  // translation by 1/L and leaves the noise-free solution exact.
  const double scale_mm = TranslationScale_mm(usable);
  // The null space of the stacked 6m×8 system is that of its 8×8 normal matrix: accumulating
  // TᵀT needs no 6m×8 matrix (m grows as n²) and a fixed-size symmetric eigensolver, whose
  // eigenvectors of the two smallest eigenvalues span the same plane as V's last two columns.
  Matrix8d normal = Matrix8d::Zero();
  for (const HandEyeMotion& motion : usable) {
    const Matrix68d rows = MotionRows(motion, scale_mm);
    normal.noalias() += rows.transpose() * rows;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix8d> eigen(normal);  // eigenvalues ascending
  const Eigen::Matrix<double, 8, 1> x =
      UnitDualQuaternionIn(eigen.eigenvectors().col(0), eigen.eigenvectors().col(1));
  DualQuaternion dq;
  dq.real = Eigen::Quaterniond(x(0), x(1), x(2), x(3));
  dq.dual = Eigen::Quaterniond(scale_mm * x(4), scale_mm * x(5), scale_mm * x(6), scale_mm * x(7));
  solution.x = dq.ToRigid();
  return solution;
}

double StationAxisSpread_deg(const std::vector<HandEyeStation>& stations,
                             const DaniilidisOptions& options) {
  AxEqualsXbSolution counts;
  const std::vector<HandEyeMotion> usable =
      UsableMotions(StationMotions(stations), options, &counts);
  return usable.empty() ? 0.0 : AxisSpread_deg(usable);
}

Rigid3 SolveYGivenX(const std::vector<HandEyeStation>& stations, const Rigid3& shaftToShaftBody) {
  if (stations.empty()) throw InputError("hand-eye calibration", "stations", "at least 1", "0");
  Eigen::Matrix4d rotationSum = Eigen::Matrix4d::Identity();
  rotationSum.topLeftCorner<3, 3>().setZero();
  for (const HandEyeStation& station : stations) {
    const Rigid3 y =
        ShaftBodyToEmBody(station) * shaftToShaftBody * station.shaftToEmTracker.inverse();
    rotationSum.topLeftCorner<3, 3>() += y.linear();
  }
  // The chordal L2 mean is the rotation nearest to the sum: its polar factor.
  Rigid3 result = Orthonormalized(rotationSum);
  Eigen::Vector3d translationSum = Eigen::Vector3d::Zero();
  for (const HandEyeStation& station : stations) {
    translationSum += ShaftBodyToEmBody(station) * shaftToShaftBody.translation() -
                      result.linear() * station.shaftToEmTracker.translation();
  }
  result.translation() = translationSum / static_cast<double>(stations.size());
  return result;
}

namespace {

std::vector<HandEyeStation> EvenlySpaced(const std::vector<HandEyeStation>& stations, int count) {
  if (count < 2 || static_cast<int>(stations.size()) <= count) return stations;
  std::vector<HandEyeStation> subset;
  subset.reserve(count);
  for (int k = 0; k < count; ++k) {
    subset.push_back(stations[(k * (stations.size() - 1)) / (count - 1)]);
  }
  return subset;
}

}  // namespace

HandEyeClosedForm SolveHandEyeClosedForm(const std::vector<HandEyeStation>& stations,
                                         const DaniilidisOptions& options) {
  HandEyeClosedForm result;
  result.axEqualsXb = SolveAxEqualsXbDaniilidis(
      StationMotions(EvenlySpaced(stations, options.maxStationsForMotions)), options);
  result.shaftToShaftBody = result.axEqualsXb.x;
  result.emTrackerToEmBody = SolveYGivenX(stations, result.shaftToShaftBody);
  return result;
}

}  // namespace emtrust
