#include "Core/Calibration/BendingCalibration.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/rotation.h>
#include <ceres/solver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <limits>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

// One sample's pose error, whitened: the predicted TipToShaft (base tilt as a rotation vector in
// Shaft's xy plane, base translation, end quaternion and translation, length, the sample's a, b)
// against the measured one, position in mm and rotation (twice the error quaternion's vector).
struct PoseError {
  template <typename T>
  bool operator()(const T* tilt, const T* baseTranslation, const T* endRotation,
                  const T* endTranslation, const T* length, const T* bending, T* residual) const {
    T arcRotation[3], arcTranslation[3];
    ArcEnd(bending[0], bending[1], length[0], arcRotation, arcTranslation);
    const T tiltVector[3] = {tilt[0], tilt[1], T(0.0)};
    // translation: t_A + R_A (t_E + R_E t_B)
    T endInArc[3], inBase[3], inShaft[3];
    ceres::AngleAxisRotatePoint(arcRotation, endTranslation, endInArc);
    for (int k = 0; k < 3; ++k) inBase[k] = endInArc[k] + arcTranslation[k];
    ceres::AngleAxisRotatePoint(tiltVector, inBase, inShaft);
    for (int k = 0; k < 3; ++k) {
      residual[k] = (inShaft[k] + baseTranslation[k] - T(position[k])) / T(positionNoise_mm);
    }
    T qTilt[4], qArc[4], qTiltArc[4], qEnd[4], qPredicted[4];
    ceres::AngleAxisToQuaternion(tiltVector, qTilt);
    ceres::AngleAxisToQuaternion(arcRotation, qArc);
    // Eigen's coefficient order (x, y, z, w) to Ceres' (w, x, y, z).
    qEnd[0] = endRotation[3];
    qEnd[1] = endRotation[0];
    qEnd[2] = endRotation[1];
    qEnd[3] = endRotation[2];
    ceres::QuaternionProduct(qTilt, qArc, qTiltArc);
    ceres::QuaternionProduct(qTiltArc, qEnd, qPredicted);
    const T qMeasuredInverse[4] = {T(rotation.w()), T(-rotation.x()), T(-rotation.y()),
                                   T(-rotation.z())};
    T qError[4];
    ceres::QuaternionProduct(qMeasuredInverse, qPredicted, qError);
    const T sign = qError[0] < T(0.0) ? T(-2.0) : T(2.0);
    for (int k = 0; k < 3; ++k) residual[3 + k] = sign * qError[1 + k] / T(rotationNoise_rad);
    return true;
  }

  Eigen::Vector3d position;
  Eigen::Quaterniond rotation;
  double positionNoise_mm;
  double rotationNoise_rad;
};

struct Parameters {
  double tilt[2] = {0.0, 0.0};
  Eigen::Vector3d baseTranslation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond endRotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d endTranslation = Eigen::Vector3d::Zero();
  double length = 0.0;
  std::vector<Eigen::Vector2d> bendings;

  BendingModel Model() const {
    BendingModel model;
    const Eigen::Vector3d w(tilt[0], tilt[1], 0.0);
    if (w.norm() > 0.0) {
      model.bendBaseToShaft.linear() =
          Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    }
    model.bendBaseToShaft.translation() = baseTranslation;
    model.tipToBendEnd.linear() = endRotation.normalized().toRotationMatrix();
    model.tipToBendEnd.translation() = endTranslation;
    model.length_mm = length;
    return model;
  }
  std::vector<Bending> Bendings() const {
    std::vector<Bending> out;
    for (const Eigen::Vector2d& b : bendings) out.push_back({b.x(), b.y()});
    return out;
  }
};

void FromModel(const BendingModel& model, const std::vector<Bending>& bendings, Parameters* p) {
  const Eigen::AngleAxisd tilt(model.bendBaseToShaft.linear());
  p->tilt[0] = tilt.angle() * tilt.axis().x();
  p->tilt[1] = tilt.angle() * tilt.axis().y();
  p->baseTranslation = model.bendBaseToShaft.translation();
  p->endRotation = Eigen::Quaterniond(model.tipToBendEnd.linear());
  p->endTranslation = model.tipToBendEnd.translation();
  p->length = model.length_mm;
  p->bendings.clear();
  for (const Bending& b : bendings) p->bendings.emplace_back(b.a_rad, b.b_rad);
}

Eigen::Quaterniond MeanRotation(const std::vector<Rigid3>& poses) {
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  for (const Rigid3& pose : poses) {
    const Eigen::Vector4d q = Eigen::Quaterniond(pose.linear()).coeffs();
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(scatter);
  return Eigen::Quaterniond(Eigen::Vector4d(eigen.eigenvectors().col(3))).normalized();
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd angleAxis(rotation);
  return angleAxis.angle() * angleAxis.axis();
}

// The closed-form start for the section's axis `axis` (in Shaft coordinates), and its linear
// translation residual (sum of squares, mm²).
Parameters Start(const std::vector<Rigid3>& poses, const Eigen::Matrix3d& meanRotation,
                 const Eigen::Vector3d& axis, double* translationCost) {
  Parameters start;
  const Eigen::Quaterniond tiltRotation =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  const Eigen::AngleAxisd tilt(tiltRotation);
  start.tilt[0] = tilt.angle() * tilt.axis().x();
  start.tilt[1] = tilt.angle() * tilt.axis().y();
  const Eigen::Matrix3d base = tiltRotation.toRotationMatrix();
  start.endRotation = Eigen::Quaterniond(base.transpose() * meanRotation);
  const std::size_t n = poses.size();
  Eigen::MatrixXd design(3 * n, 7);
  Eigen::VectorXd measured(3 * n);
  start.bendings.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d w =
        base.transpose() * RotationVector(poses[i].linear() * meanRotation.transpose());
    start.bendings[i] = Eigen::Vector2d(w.y(), -w.x());
    const Bending bending{w.y(), -w.x()};
    const Rigid3 unitArc = BendEndToBendBase(bending, 1.0);
    design.block<3, 3>(3 * i, 0) = Eigen::Matrix3d::Identity();
    design.block<3, 1>(3 * i, 3) = base * unitArc.translation();
    design.block<3, 3>(3 * i, 4) = base * unitArc.linear();
    measured.segment<3>(3 * i) = poses[i].translation();
  }
  const Eigen::VectorXd x = design.colPivHouseholderQr().solve(measured);
  start.baseTranslation = x.head<3>();
  start.length = std::max(0.0, x(3));
  start.endTranslation = x.tail<3>();
  *translationCost =
      (design * x - measured).squaredNorm() + (x(3) < 0.0 ? 1e12 * x(3) * x(3) : 0.0);
  return start;
}

// Ceres' cost (half the sum of squared whitened residuals) at convergence; with `fixTilt` the
// base's axis, and so the straight pose, stays where `p` has it.
double Refine(const std::vector<Rigid3>& poses, const BendingCalibrationOptions& options,
              Parameters* p, bool fixTilt = false) {
  ceres::Problem problem;
  const double rotationNoise_rad = RadFromDeg(options.rotationNoise_deg);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    auto* cost = new ceres::AutoDiffCostFunction<PoseError, 6, 2, 3, 4, 3, 1, 2>(
        new PoseError{poses[i].translation(), Eigen::Quaterniond(poses[i].linear()),
                      options.positionNoise_mm, rotationNoise_rad});
    problem.AddResidualBlock(cost, nullptr, p->tilt, p->baseTranslation.data(),
                             p->endRotation.coeffs().data(), p->endTranslation.data(), &p->length,
                             p->bendings[i].data());
  }
  problem.SetManifold(p->endRotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  problem.SetParameterLowerBound(&p->length, 0, 0.0);
  if (fixTilt) problem.SetParameterBlockConstant(p->tilt);
  ceres::Solver::Options solverOptions;
  solverOptions.linear_solver_type = ceres::DENSE_SCHUR;
  solverOptions.max_num_iterations = options.maxIterations;
  solverOptions.function_tolerance = 1e-16;
  solverOptions.gradient_tolerance = 1e-16;
  solverOptions.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions, &problem, &summary);
  return summary.final_cost;
}

void RequireSweep(const BendingCalibrationResult& result,
                  const BendingCalibrationOptions& options) {
  const double sweep = RadFromDeg(options.minimumSweep_deg);
  const bool bothWays = result.minimum.a_rad <= -sweep && result.maximum.a_rad >= sweep &&
                        result.minimum.b_rad <= -sweep && result.maximum.b_rad >= sweep;
  if (bothWays) return;
  throw InputError("bending calibration", "samples",
                   "a sweep bending at least " + std::to_string(options.minimumSweep_deg) +
                       "° each way in both parameters",
                   "a from " + std::to_string(DegFromRad(result.minimum.a_rad)) + " to " +
                       std::to_string(DegFromRad(result.maximum.a_rad)) + "°, b from " +
                       std::to_string(DegFromRad(result.minimum.b_rad)) + " to " +
                       std::to_string(DegFromRad(result.maximum.b_rad)) + "°");
}

void Summarize(const std::vector<Rigid3>& poses, BendingCalibrationResult* result) {
  double squares_mm2 = 0.0, squares_rad2 = 0.0;
  result->minimum = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  result->maximum = {-result->minimum.a_rad, -result->minimum.b_rad};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Bending& b = result->fitted[i];
    const Rigid3 error = poses[i].inverse() * TipToShaftOf(result->model, b);
    squares_mm2 += error.translation().squaredNorm();
    const double angle = RotationAngle(error);
    squares_rad2 += angle * angle;
    result->minimum = {std::min(result->minimum.a_rad, b.a_rad),
                       std::min(result->minimum.b_rad, b.b_rad)};
    result->maximum = {std::max(result->maximum.a_rad, b.a_rad),
                       std::max(result->maximum.b_rad, b.b_rad)};
  }
  result->residualRms_mm = std::sqrt(squares_mm2 / double(poses.size()));
  result->residualRms_deg = DegFromRad(std::sqrt(squares_rad2 / double(poses.size())));
}

}  // namespace

BendingCalibrationResult CalibrateBending(const std::vector<Rigid3>& tipToShaft,
                                          const BendingCalibrationOptions& options) {
  const int n = int(tipToShaft.size());
  if (n < options.minimumSamples) {
    throw InputError("bending calibration", "samples",
                     "at least " + std::to_string(options.minimumSamples) + " tip poses",
                     std::to_string(n));
  }
  const Eigen::Matrix3d mean = MeanRotation(tipToShaft).toRotationMatrix();
  Eigen::MatrixXd vectors(3, n);
  for (int i = 0; i < n; ++i)
    vectors.col(i) = RotationVector(tipToShaft[i].linear() * mean.transpose());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(vectors, Eigen::ComputeFullU);
  const Eigen::Vector3d normal = svd.matrixU().col(2);
  BendingCalibrationResult best;
  double bestCost = std::numeric_limits<double>::infinity();
  for (const double sense : {1.0, -1.0}) {
    double translationCost = 0.0;
    Parameters p = Start(tipToShaft, mean, sense * normal, &translationCost);
    double cost = Refine(tipToShaft, options, &p);
    // A section shows its straight pose only weakly (it differs from a hinge at its middle by
    // O(L θ³), the pseudo-rigid-body approximation, and a hinge's is free): the fit with the
    // straight pose at the sweep's mean is kept unless the free one explains the data better
    // by a likelihood ratio beyond chance (χ² of 2 degrees of freedom, 1 %: 9.21).
    Parameters centred = p;
    std::vector<Bending> bendings = p.Bendings();
    BendingModel model = p.Model();
    Recentre(&model, &bendings);
    FromModel(model, bendings, &centred);
    const double centredCost = Refine(tipToShaft, options, &centred, /*fixTilt=*/true);
    if (2.0 * (centredCost - cost) < 9.21) {
      p = centred;
      cost = centredCost;
    }
    if (cost >= bestCost) continue;
    bestCost = cost;
    best.model = p.Model();
    best.fitted.resize(n);
    for (int i = 0; i < n; ++i) best.fitted[i] = {p.bendings[i].x(), p.bendings[i].y()};
    CentreHinge(&best.model, &best.fitted);
  }
  best.samples = n;
  Summarize(tipToShaft, &best);
  const double noise2_mm2 = options.positionNoise_mm * options.positionNoise_mm;
  best.modelError_mm =
      std::sqrt(std::max(0.0, best.residualRms_mm * best.residualRms_mm - noise2_mm2));
  RequireSweep(best, options);
  const double limit_mm = options.maximumResidualFactor * options.positionNoise_mm;
  const double limit_deg = options.maximumResidualFactor * options.rotationNoise_deg;
  if (best.residualRms_mm > limit_mm || best.residualRms_deg > limit_deg) {
    throw InputError("bending calibration", "samples",
                     "poses a bending section explains (residual RMS at most " +
                         std::to_string(limit_mm) + " mm, " + std::to_string(limit_deg) + "°)",
                     std::to_string(best.residualRms_mm) + " mm, " +
                         std::to_string(best.residualRms_deg) +
                         "°: metal near the sensors, a loose sensor, or no bending section");
  }
  return best;
}

}  // namespace emtrust
