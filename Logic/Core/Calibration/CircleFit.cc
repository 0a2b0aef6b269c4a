#include "Core/Calibration/CircleFit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/RigidTransform.h"

namespace emtrust {
namespace {

constexpr int kMinimumPoints = 5;

// Six parameters about a current circle: centre offset (3), normal tilt along two in-plane
// axes (2), radius offset (1). The tilt keeps the normal unit without a constraint.
using Parameters = Eigen::Matrix<double, 6, 1>;

Circle3 Moved(const Circle3& circle, const Parameters& step) {
  const Eigen::Vector3d e1 = circle.normal.unitOrthogonal();
  const Eigen::Vector3d e2 = circle.normal.cross(e1);
  Circle3 moved = circle;
  moved.centre_mm += step.head<3>();
  moved.normal = (circle.normal + step[3] * e1 + step[4] * e2).normalized();
  moved.radius_mm += step[5];
  return moved;
}

// The two residuals of a point whose squares sum to its squared distance from the circle.
Eigen::Vector2d Residual(const Circle3& circle, const Eigen::Vector3d& p) {
  const Eigen::Vector3d offset = p - circle.centre_mm;
  const double height = circle.normal.dot(offset);
  const double inPlane = (offset - height * circle.normal).norm();
  return Eigen::Vector2d(inPlane - circle.radius_mm, height);
}

double Cost(const Circle3& circle, const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) sum += Residual(circle, p).squaredNorm();
  return sum;
}

// Plane by principal components, then the Kåsa fit in it: x² + y² = 2ax + 2by + c is linear in
// (a, b, c), centre (a, b), radius √(c + a² + b²).
Circle3 AlgebraicCircle(const std::vector<Eigen::Vector3d>& points, const char* source) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  if (!(eigen.eigenvalues()[1] > 1e-12 * std::max(1.0, eigen.eigenvalues()[2]))) {
    throw InputError(source, "points", "a circular arc", "collinear points");
  }
  const Eigen::Vector3d e1 = eigen.eigenvectors().col(2);
  const Eigen::Vector3d e2 = eigen.eigenvectors().col(1);
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = e1.dot(points[i] - mean);
    const double y = e2.dot(points[i] - mean);
    a.row(Eigen::Index(i)) << 2.0 * x, 2.0 * y, 1.0;
    b[Eigen::Index(i)] = x * x + y * y;
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  Circle3 circle;
  circle.centre_mm = mean + s[0] * e1 + s[1] * e2;
  circle.normal = eigen.eigenvectors().col(0);
  circle.radius_mm = std::sqrt(std::max(0.0, s[2] + s[0] * s[0] + s[1] * s[1]));
  return circle;
}

// Levenberg–Marquardt on the geometric distance, Jacobian by central differences (six
// parameters: cheap, and exact enough for a smooth residual away from the centre).
Circle3 RefineGeometric(Circle3 circle, const std::vector<Eigen::Vector3d>& points,
                        int maxIterations) {
  double lambda = 1e-3;
  double cost = Cost(circle, points);
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Parameters gradient = Parameters::Zero();
    for (const Eigen::Vector3d& p : points) {
      Eigen::Matrix<double, 2, 6> jacobian;
      for (int k = 0; k < 6; ++k) {
        Parameters h = Parameters::Zero();
        h[k] = 1e-6;
        jacobian.col(k) = (Residual(Moved(circle, h), p) - Residual(Moved(circle, -h), p)) / 2e-6;
      }
      normal += jacobian.transpose() * jacobian;
      gradient += jacobian.transpose() * Residual(circle, p);
    }
    bool improved = false;
    while (!improved && lambda < 1e12) {
      Eigen::Matrix<double, 6, 6> damped = normal;
      damped.diagonal() *= 1.0 + lambda;
      const Parameters step = -damped.ldlt().solve(gradient);
      const Circle3 candidate = Moved(circle, step);
      const double candidateCost = Cost(candidate, points);
      if (candidateCost <= cost) {
        improved = true;
        const bool converged = cost - candidateCost <= 1e-15 * (1.0 + cost);
        circle = candidate;
        cost = candidateCost;
        lambda = std::max(1e-9, lambda * 0.1);
        if (converged) return circle;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return circle;
}

double ArcCovered_deg(const Circle3& circle, const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Vector3d e1 = circle.normal.unitOrthogonal();
  const Eigen::Vector3d e2 = circle.normal.cross(e1);
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    angles.push_back(std::atan2(e2.dot(p - circle.centre_mm), e1.dot(p - circle.centre_mm)));
  }
  std::sort(angles.begin(), angles.end());
  double largestGap = angles.front() + 2.0 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) {
    largestGap = std::max(largestGap, angles[i] - angles[i - 1]);
  }
  return DegFromRad(2.0 * kPi - largestGap);
}

double RobustSigma_mm(std::vector<double> residuals) {
  const auto middle = residuals.begin() + long(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  return 1.4826 * *middle;
}

}  // namespace

double DistanceFromCircle_mm(const Circle3& circle, const Eigen::Vector3d& point_mm) {
  return Residual(circle, point_mm).norm();
}

Circle3 FitCircle3(const std::vector<Eigen::Vector3d>& points_mm, const char* source,
                   const CircleFitOptions& options) {
  if (points_mm.size() < std::size_t(kMinimumPoints)) {
    throw InputError(source, "points", "at least " + std::to_string(kMinimumPoints),
                     std::to_string(points_mm.size()));
  }
  std::vector<Eigen::Vector3d> inliers = points_mm;
  Circle3 circle = AlgebraicCircle(inliers, source);
  for (int round = 0; round <= options.maxRejectionRounds; ++round) {
    circle = RefineGeometric(circle, inliers, options.maxRefinementIterations);
    std::vector<double> residuals;
    for (const Eigen::Vector3d& p : points_mm)
      residuals.push_back(DistanceFromCircle_mm(circle, p));
    const double limit_mm =
        std::max(options.minOutlierDistance_mm, options.outlierSigmas * RobustSigma_mm(residuals));
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < points_mm.size(); ++i) {
      if (residuals[i] <= limit_mm) kept.push_back(points_mm[i]);
    }
    if (kept.size() < std::size_t(kMinimumPoints)) {
      throw InputError(source, "points", "a circle through most of them",
                       std::to_string(kept.size()) + " points within " + std::to_string(limit_mm) +
                           " mm of the best circle");
    }
    const bool settled = kept.size() == inliers.size();
    inliers = std::move(kept);
    if (settled) break;
  }
  double sum = 0.0;
  for (const Eigen::Vector3d& p : inliers) sum += Residual(circle, p).squaredNorm();
  circle.residualRms_mm = std::sqrt(sum / double(inliers.size()));
  circle.arc_deg = ArcCovered_deg(circle, inliers);
  circle.inliers = int(inliers.size());
  circle.outliers = int(points_mm.size() - inliers.size());
  return circle;
}

}  // namespace emtrust
