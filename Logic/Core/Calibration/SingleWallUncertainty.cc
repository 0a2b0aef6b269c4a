#include <ceres/covariance.h>
#include <ceres/manifold.h>

#include <cmath>
#include <limits>
#include <utility>

#include "Core/Calibration/SingleWallCost.h"

namespace emtrust::singlewall_internal {
namespace {

constexpr int kPoseTangent = 8;  // rotation 3, translation 3, spacing 2

using PoseVector = Eigen::Matrix<double, kPoseTangent, 1>;

// The corner's position in Tip for the parameters moved by `delta` in the tangent spaces.
Eigen::Vector3d CornerAt(const Parameters& p, const PoseVector& delta,
                         const Eigen::Vector2d& corner_px) {
  Eigen::Quaterniond rotation;
  ceres::EigenQuaternionManifold().Plus(p.rotation.coeffs().data(), delta.data(),
                                        rotation.coeffs().data());
  const Eigen::Vector3d inImage(corner_px.x() * (p.spacing.x() + delta(6)),
                                corner_px.y() * (p.spacing.y() + delta(7)), 0.0);
  return rotation * inImage + p.translation + delta.segment<3>(3);
}

}  // namespace

double CornerUncertainty_mm(ceres::Problem& problem, Parameters& p, double residualVariance,
                            const Eigen::Vector2d& imageSize_px) {
  const double* blocks[] = {p.rotation.coeffs().data(), p.translation.data(), p.spacing.data()};
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) pairs.emplace_back(blocks[a], blocks[b]);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;  // reports rank deficiency instead of failing hard
  ceres::Covariance covariance(options);
  if (!covariance.Compute(pairs, &problem)) return std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, kPoseTangent, kPoseTangent, Eigen::RowMajor> tangent;
  if (!covariance.GetCovarianceMatrixInTangentSpace({blocks[0], blocks[1], blocks[2]},
                                                    tangent.data())) {
    return std::numeric_limits<double>::infinity();
  }
  const Eigen::Matrix<double, kPoseTangent, kPoseTangent> scaled = residualVariance * tangent;
  constexpr double kStep = 1e-6;  // tangent units: rad, mm and mm/px
  double largest_mm = 0.0;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(imageSize_px.x(), 0),
                                        Eigen::Vector2d(0, imageSize_px.y()), imageSize_px}) {
    Eigen::Matrix<double, 3, kPoseTangent> jacobian;
    for (int k = 0; k < kPoseTangent; ++k) {
      const PoseVector step = PoseVector::Unit(k) * kStep;
      jacobian.col(k) = (CornerAt(p, step, corner) - CornerAt(p, -step, corner)) / (2 * kStep);
    }
    const Eigen::Matrix3d position = jacobian * scaled * jacobian.transpose();
    largest_mm = std::max(largest_mm, std::sqrt(std::max(0.0, position.trace())));
  }
  return largest_mm;
}

}  // namespace emtrust::singlewall_internal
