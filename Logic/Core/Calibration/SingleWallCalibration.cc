#include "Core/Calibration/SingleWallCalibration.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <ceres/sphere_manifold.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "Core/Calibration/SingleWallCost.h"
#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

using singlewall_internal::Parameters;

constexpr const char* kSource = "single-wall calibration";
constexpr double kDegreesPerRadian = 57.29577951308232;
constexpr int kTangentParameters = 11;  // rotation 3, translation 3, spacing 2, wall 2 + 1
constexpr double kMadToSigma = 1.4826;  // for Gaussian residuals

double OrientationSpread_deg(const std::vector<SingleWallObservation>& observations) {
  const Eigen::Quaterniond first(observations.front().tipToReference.linear());
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const SingleWallObservation& o : observations) {
    const Eigen::Quaterniond q(o.tipToReference.linear());
    sum += (q.dot(first) < 0 ? -1.0 : 1.0) * q.coeffs();  // q and −q are the same rotation
  }
  const Eigen::Quaterniond mean(Eigen::Vector4d(sum.normalized()));
  double spread = 0.0;
  for (const SingleWallObservation& o : observations) {
    spread = std::max(
        spread, RotationAngle(mean.toRotationMatrix().transpose() * o.tipToReference.linear()));
  }
  return spread * kDegreesPerRadian;
}

// Wall distances of an observation's two points.
std::array<double, 2> Distances(const SingleWallObservation& o, const ScaledImagePose& image,
                                const Plane& wall) {
  return {wall.SignedDistance(o.tipToReference * image.PixelToTip(o.first_px)),
          wall.SignedDistance(o.tipToReference * image.PixelToTip(o.last_px))};
}

double RobustSigma(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return kMadToSigma * *middle;  // the values are absolute residuals about a zero centre
}

struct Solve {
  std::unique_ptr<ceres::Problem> problem;
  int iterations = 0;
};

Solve Minimise(const std::vector<SingleWallObservation>& observations, const std::vector<bool>& use,
               double huberScale_mm, int maxIterations, Parameters* p) {
  Solve solve;
  solve.problem = std::make_unique<ceres::Problem>();
  ceres::Problem& problem = *solve.problem;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!use[i]) continue;
    for (const Eigen::Vector2d& pixel : {observations[i].first_px, observations[i].last_px}) {
      ceres::LossFunction* loss = huberScale_mm > 0 ? new ceres::HuberLoss(huberScale_mm) : nullptr;
      problem.AddResidualBlock(
          singlewall_internal::WallDistance::Create(observations[i].tipToReference, pixel), loss,
          p->rotation.coeffs().data(), p->translation.data(), p->spacing.data(), p->normal.data(),
          &p->distance);
    }
  }
  problem.SetManifold(p->rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  problem.SetManifold(p->normal.data(), new ceres::SphereManifold<3>);
  for (int k = 0; k < 2; ++k) problem.SetParameterLowerBound(p->spacing.data(), k, 1e-9);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = maxIterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  solve.iterations = static_cast<int>(summary.iterations.size());
  return solve;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

SingleWallResult CalibrateSingleWall(const std::vector<SingleWallObservation>& observations,
                                     const Eigen::Vector2d& imageSize_px,
                                     const SingleWallOptions& options) {
  const int count = static_cast<int>(observations.size());
  if (count < options.minimumObservations) {
    throw InputError(kSource, "observations",
                     "at least " + std::to_string(options.minimumObservations) +
                         " B-scans with a detected wall line",
                     std::to_string(count));
  }
  SingleWallResult result;
  result.orientationSpread_deg = OrientationSpread_deg(observations);
  if (result.orientationSpread_deg < options.minimumOrientationSpread_deg) {
    throw InputError(kSource, "probe orientations",
                     "a spread of at least " + Number(options.minimumOrientationSpread_deg) +
                         "° (tilt and turn the probe against the wall)",
                     Number(result.orientationSpread_deg) + "°");
  }
  std::string reason;
  const std::optional<SingleWallStart> start = InitialiseSingleWallRobustly(observations, &reason);
  if (!start) throw InputError(kSource, "linear start", "a unique solution", reason);
  result.start = *start;

  Parameters p(*start);
  std::vector<bool> use(observations.size(), true);
  const double huber_mm =
      std::max(1.345 * kMadToSigma * MedianWallDistance_mm(observations, *start), 1e-3);
  Minimise(observations, use, huber_mm, options.maxIterations, &p);

  std::vector<double> absolute;
  for (const SingleWallObservation& o : observations) {
    for (double r : Distances(o, p.Image(), p.Wall())) absolute.push_back(std::abs(r));
  }
  const double limit_mm =
      std::max(options.outlierSigmas * RobustSigma(absolute), options.minimumOutlier_mm);
  for (std::size_t i = 0; i < observations.size(); ++i) {
    use[i] = std::max(absolute[2 * i], absolute[2 * i + 1]) <= limit_mm;
  }
  result.inliers = static_cast<int>(std::count(use.begin(), use.end(), true));
  if (result.inliers < options.minimumObservations) {
    throw InputError(kSource, "inliers",
                     "at least " + std::to_string(options.minimumObservations) +
                         " observations within " + Number(limit_mm) + " mm of the wall",
                     std::to_string(result.inliers));
  }
  // Plain least squares over the inliers: the efficient estimate for Gaussian noise, and the one
  // whose covariance the uncertainty below assumes.
  Solve final = Minimise(observations, use, 0.0, options.maxIterations, &p);
  result.iterations = final.iterations;
  result.image = p.Image();
  result.wall = p.Wall();
  result.inlier = use;
  double sumOfSquares = 0.0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const std::array<double, 2> r = Distances(observations[i], result.image, result.wall);
    result.residuals_mm.push_back(std::sqrt(0.5 * (r[0] * r[0] + r[1] * r[1])));
    if (!use[i]) continue;
    sumOfSquares += r[0] * r[0] + r[1] * r[1];
    result.residualMax_mm = std::max({result.residualMax_mm, std::abs(r[0]), std::abs(r[1])});
  }
  result.residualRms_mm = std::sqrt(sumOfSquares / (2.0 * result.inliers));
  const double variance = sumOfSquares / std::max(1, 2 * result.inliers - kTangentParameters);
  result.cornerUncertainty_mm =
      singlewall_internal::CornerUncertainty_mm(*final.problem, p, variance, imageSize_px);
  if (!(result.cornerUncertainty_mm <= options.maximumCornerUncertainty_mm)) {
    throw InputError(
        kSource, "image corner uncertainty",
        "at most " + Number(options.maximumCornerUncertainty_mm) +
            " mm (1 sigma): the wall was seen from too few directions, or in too few frames for "
            "the tracker's noise",
        std::isfinite(result.cornerUncertainty_mm) ? Number(result.cornerUncertainty_mm) + " mm"
                                                   : "undetermined (singular covariance)");
  }
  return result;
}

}  // namespace emtrust
