#include "Core/Tracking/TipModelFit.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>

namespace emtrust {
namespace {

constexpr double kRangeMargin_rad = 5.0 * M_PI / 180.0;
constexpr double kConverged_rad = 1e-11;

// The measured tip in the bending base's frame, against which the arc is compared.
struct FitData {
  Eigen::Vector3d tipOnEnd;         // TipToBendEnd's translation
  Eigen::Vector3d measuredTip;      // measured TipToBendBase's translation
  Eigen::Matrix3d endFromMeasured;  // R_E · R_Mᵀ: the arc's rotation times it is I at a fit
  double length_mm = 0.0;
  double positionWeight = 1.0;  // 1 / σ per axis
  double rotationWeight = 1.0;
};

// r = (p_model − p_measured) / σ_p and the sine vector of R_arc · R_E · R_Mᵀ over σ_r. The arc's
// rotation by Rodrigues with the same smooth factors as its translation:
//   R = I + sinθ/θ · [w]× + (1 − cos θ)/θ² · [w]×²,  w = (−b, a, 0).
template <typename T>
void Residual(const T& a, const T& b, const FitData& d, T r[6]) {
  T w[3], t[3];
  ArcEnd(a, b, T(d.length_mm), w, t);
  T versine, sine;
  ArcFactors(a * a + b * b, &versine, &sine);
  Eigen::Matrix<T, 3, 3> skew;
  skew << T(0.0), -w[2], w[1], w[2], T(0.0), -w[0], -w[1], w[0], T(0.0);
  const Eigen::Matrix<T, 3, 3> rotation =
      Eigen::Matrix<T, 3, 3>::Identity() + sine * skew + versine * skew * skew;
  const Eigen::Matrix<T, 3, 1> tip = rotation * d.tipOnEnd.cast<T>() +
                                     Eigen::Matrix<T, 3, 1>(t[0], t[1], t[2]) -
                                     d.measuredTip.cast<T>();
  const Eigen::Matrix<T, 3, 3> error = rotation * d.endFromMeasured.cast<T>();
  const T half(0.5 * d.rotationWeight);
  for (int i = 0; i < 3; ++i) r[i] = tip[i] * T(d.positionWeight);
  r[3] = half * (error(2, 1) - error(1, 2));
  r[4] = half * (error(0, 2) - error(2, 0));
  r[5] = half * (error(1, 0) - error(0, 1));
}

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, 2>;

double Evaluate(const Eigen::Vector2d& x, const FitData& d, Vector6* r, Jacobian* jacobian) {
  using Dual = ceres::Jet<double, 2>;
  Dual residual[6];
  Residual(Dual(x[0], 0), Dual(x[1], 1), d, residual);
  for (int i = 0; i < 6; ++i) {
    (*r)[i] = residual[i].a;
    jacobian->row(i) = residual[i].v.transpose();
  }
  return r->squaredNorm();
}

Eigen::Vector2d Clamped(const TipModelFitSettings& settings, const Eigen::Vector2d& x) {
  return {std::clamp(x[0], settings.minimum.a_rad - kRangeMargin_rad,
                     settings.maximum.a_rad + kRangeMargin_rad),
          std::clamp(x[1], settings.minimum.b_rad - kRangeMargin_rad,
                     settings.maximum.b_rad + kRangeMargin_rad)};
}

Rigid3 MeasuredTipToBendBase(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                             const Rigid3& tipToTracker) {
  return (shaftToTracker * settings.model.bendBaseToShaft).inverse() * tipToTracker;
}

}  // namespace

Bending BendingFromRotation(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                            const Rigid3& tipToTracker) {
  const Rigid3 measured = MeasuredTipToBendBase(settings, shaftToTracker, tipToTracker);
  const Eigen::AngleAxisd arc(measured.linear() * settings.model.tipToBendEnd.linear().transpose());
  const Eigen::Vector3d w = arc.angle() * arc.axis();
  const Eigen::Vector2d x = Clamped(settings, {w.y(), -w.x()});
  return {x[0], x[1]};
}

void FitTipModel(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                 const Rigid3& tipToTracker, const Bending& start, TipModelFit* fit) {
  const Rigid3 measured = MeasuredTipToBendBase(settings, shaftToTracker, tipToTracker);
  FitData d;
  d.tipOnEnd = settings.model.tipToBendEnd.translation();
  d.measuredTip = measured.translation();
  d.endFromMeasured = settings.model.tipToBendEnd.linear() * measured.linear().transpose();
  d.length_mm = settings.model.length_mm;
  d.positionWeight = std::sqrt(3.0) / settings.noise_mm;
  d.rotationWeight = std::sqrt(3.0) / (settings.noise_deg * M_PI / 180.0);

  Eigen::Vector2d x = Clamped(settings, {start.a_rad, start.b_rad});
  Vector6 r;
  Jacobian jacobian;
  double cost = Evaluate(x, d, &r, &jacobian);
  double damping = 1e-6;
  int iteration = 0;
  for (; iteration < settings.maxIterations && damping < 1e8; ++iteration) {
    const Eigen::Matrix2d normal = jacobian.transpose() * jacobian;
    const Eigen::Matrix2d damped = normal +
                                   damping * Eigen::Matrix2d(normal.diagonal().asDiagonal()) +
                                   1e-12 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d next =
        Clamped(settings, x - damped.ldlt().solve(jacobian.transpose() * r));
    const double step = (next - x).norm();
    // Below this the cost changes only by rounding: converged (1e-11 rad is 1e-9 mm at 100 mm).
    if (step < kConverged_rad) break;
    Vector6 nextR;
    Jacobian nextJacobian;
    const double nextCost = Evaluate(next, d, &nextR, &nextJacobian);
    if (nextCost > cost) {
      damping *= 10.0;
      continue;
    }
    x = next;
    r = nextR;
    jacobian = nextJacobian;
    cost = nextCost;
    damping = std::max(1e-9, damping / 10.0);
  }
  fit->bending = {x[0], x[1]};
  fit->iterations = iteration;
  fit->chiSquare = cost;
  fit->information = jacobian.transpose() * jacobian;
  fit->tipModelToTracker = shaftToTracker * TipToShaftOf(settings.model, fit->bending);
  fit->residual_mm = (fit->tipModelToTracker.translation() - tipToTracker.translation()).norm();
  fit->residual_deg =
      RotationAngle(fit->tipModelToTracker.linear().transpose() * tipToTracker.linear()) * 180.0 /
      M_PI;
}

}  // namespace emtrust
