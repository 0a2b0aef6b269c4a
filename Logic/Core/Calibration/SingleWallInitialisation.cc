#include "Core/Calibration/SingleWallInitialisation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

namespace emtrust {
namespace {

constexpr int kUnknowns = 31;
// Below this ratio of the two smallest singular values the null space is taken as more than
// one-dimensional. Kept low: with the paper's EM noise the ratio of well-spread motion is only
// about 3 (the lifted products are weakly determined), and the refinement's covariance is the
// real test of whether the calibration is determined.
constexpr double kMinimumNullSpaceGap = 1.2;

struct Scaling {
  double pixel = 1.0;   // pixels per unit
  double length = 1.0;  // mm per unit
};

Scaling ScalingOf(const std::vector<SingleWallObservation>& observations) {
  double pixel = 0.0, length = 0.0;
  for (const SingleWallObservation& o : observations) {
    pixel = std::max({pixel, o.first_px.cwiseAbs().maxCoeff(), o.last_px.cwiseAbs().maxCoeff()});
    length = std::max(length, o.tipToReference.translation().cwiseAbs().maxCoeff());
  }
  return {std::max(pixel, 1.0), std::max(length, 1.0)};
}

// The coefficients of one point's equation, in the unknowns' order
// [n_j M_lk (j, l, k) | n_j t_l (j, l) | n_j | d], everything in scaled units.
Eigen::Matrix<double, 1, kUnknowns> EquationRow(const Eigen::Matrix3d& rotation,
                                                const Eigen::Vector3d& position,
                                                const Eigen::Vector2d& pixel) {
  Eigen::Matrix<double, 1, kUnknowns> row;
  int column = 0;
  for (int j = 0; j < 3; ++j)
    for (int l = 0; l < 3; ++l)
      for (int k = 0; k < 2; ++k) row(column++) = rotation(j, l) * pixel(k);
  for (int j = 0; j < 3; ++j)
    for (int l = 0; l < 3; ++l) row(column++) = rotation(j, l);
  for (int j = 0; j < 3; ++j) row(column++) = position(j);
  row(column) = -1.0;
  return row;
}

// The start from the null vector z: n, then M = nᵀ W and t = nᵀ V (W, V the lifted products).
std::optional<SingleWallStart> Factorise(const Eigen::Matrix<double, kUnknowns, 1>& z,
                                         const Scaling& scaling, std::string* reason) {
  const Eigen::Vector3d lifted = z.segment<3>(27);
  const double norm = lifted.norm();
  if (!(norm > 1e-9)) {
    *reason = "the lifted solution has no wall normal";
    return std::nullopt;
  }
  const Eigen::Vector3d n = lifted / norm;
  Eigen::Matrix<double, 3, 2> m = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 3; ++l) {
      for (int k = 0; k < 2; ++k) m(l, k) += n(j) * z(6 * j + 2 * l + k) / norm;
      t(l) += n(j) * z(18 + 3 * j + l) / norm;
    }
  }
  // Back to millimetres: M maps scaled pixels to scaled lengths.
  m *= scaling.length / scaling.pixel;
  t *= scaling.length;
  SingleWallStart start;
  start.image.spacing_mm = m.colwise().norm();
  if (!(start.image.spacing_mm.minCoeff() > 0.0)) {
    *reason = "the lifted solution has a zero pixel size";
    return std::nullopt;
  }
  // The nearest rotation whose first two columns are along M's (SVD of the scaled-out M padded
  // with their cross product).
  Eigen::Matrix3d axes;
  axes.col(0) = m.col(0) / start.image.spacing_mm.x();
  axes.col(1) = m.col(1) / start.image.spacing_mm.y();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(axes, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  if (rotation.determinant() < 0) {
    *reason = "the lifted solution's image axes are parallel";
    return std::nullopt;
  }
  start.image.imageToTip = Rigid3::Identity();
  start.image.imageToTip.linear() = rotation;
  start.image.imageToTip.translation() = t;
  start.wall.normal = n;
  start.wall.distance_mm = z(30) / norm * scaling.length;
  return start;
}

}  // namespace

std::optional<SingleWallStart> InitialiseSingleWall(
    const std::vector<SingleWallObservation>& observations, std::string* reason) {
  const Scaling scaling = ScalingOf(observations);
  const Eigen::Index rows = 2 * static_cast<Eigen::Index>(observations.size());
  if (rows < kUnknowns) {
    *reason = "fewer than 16 observations for the linear start";
    return std::nullopt;
  }
  // The normal matrix AᵀA instead of an SVD of A: its size does not grow with the data, and
  // the null vector's accuracy (machine epsilon over the relative eigenvalue gap, ~1e-11 here
  // after scaling) is far finer than any start needs.
  Eigen::Matrix<double, kUnknowns, kUnknowns> normal =
      Eigen::Matrix<double, kUnknowns, kUnknowns>::Zero();
  for (const SingleWallObservation& o : observations) {
    const Eigen::Matrix3d rotation = o.tipToReference.linear();
    const Eigen::Vector3d position = o.tipToReference.translation() / scaling.length;
    for (const Eigen::Vector2d& pixel : {o.first_px, o.last_px}) {
      const Eigen::Matrix<double, 1, kUnknowns> row =
          EquationRow(rotation, position, pixel / scaling.pixel);
      normal.selfadjointView<Eigen::Lower>().rankUpdate(row.transpose());
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kUnknowns, kUnknowns>> eigen(
      normal.selfadjointView<Eigen::Lower>());
  // Eigenvalues ascending; singular values of A are their square roots.
  const Eigen::VectorXd singular = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const double smallest = singular(0), next = singular(1);
  if (!(next > kMinimumNullSpaceGap * smallest) || !(next > 1e-12 * singular(kUnknowns - 1))) {
    *reason =
        "the poses do not determine the calibration (the linear system has a null space "
        "of more than one dimension): tilt and turn the probe more against the wall";
    return std::nullopt;
  }
  return Factorise(eigen.eigenvectors().col(0), scaling, reason);
}

double MedianWallDistance_mm(const std::vector<SingleWallObservation>& observations,
                             const SingleWallStart& start) {
  std::vector<double> distances;
  distances.reserve(2 * observations.size());
  for (const SingleWallObservation& o : observations) {
    for (const Eigen::Vector2d& pixel : {o.first_px, o.last_px}) {
      distances.push_back(
          std::abs(start.wall.SignedDistance(o.tipToReference * start.image.PixelToTip(pixel))));
    }
  }
  const auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  return *middle;
}

std::optional<SingleWallStart> InitialiseSingleWallRobustly(
    const std::vector<SingleWallObservation>& observations, std::string* reason, int subsets,
    int subsetSize, unsigned seed) {
  std::optional<SingleWallStart> best = InitialiseSingleWall(observations, reason);
  double bestMedian_mm = best ? MedianWallDistance_mm(observations, *best) : 0.0;
  if (static_cast<int>(observations.size()) <= subsetSize) return best;
  std::mt19937 random(seed);
  std::vector<SingleWallObservation> subset(static_cast<std::size_t>(subsetSize));
  std::string subsetReason;
  for (int k = 0; k < subsets; ++k) {
    std::sample(observations.begin(), observations.end(), subset.begin(), subset.size(), random);
    const std::optional<SingleWallStart> start = InitialiseSingleWall(subset, &subsetReason);
    if (!start) continue;
    const double median_mm = MedianWallDistance_mm(observations, *start);
    if (!best || median_mm < bestMedian_mm) {
      best = start;
      bestMedian_mm = median_mm;
    }
  }
  return best;
}

}  // namespace emtrust
