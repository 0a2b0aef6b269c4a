#include "Core/Tracking/TipModelFit.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace emtrust {
namespace {

constexpr double kRangeMargin_rad = 5.0 * M_PI / 180.0;
constexpr double kConverged_rad = 1e-11;
constexpr double kOnEdge_rad = 1e-9;

// The measured tip in the bending base's frame, against which the arc is compared.
struct FitData {
  Eigen::Vector3d tipOnEnd;            // TipToBendEnd's translation
  Eigen::Vector3d measuredTip;         // measured TipToBendBase's translation
  Eigen::Quaterniond endFromMeasured;  // q_E · q_M⁻¹: the arc's rotation times it is 1 at a fit
  double length_mm = 0.0;
  double positionWeight = 1.0;  // 1 / σ per axis
  double rotationWeight = 1.0;
};

// cos(θ/2) and sin(θ/2)/θ as functions of θ² (smooth through 0, by series below 1e-8).
template <typename T>
void HalfAngleFactors(const T& theta2, T* cosHalf, T* sinHalfOverTheta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (theta2 < T(1e-8)) {
    *cosHalf = T(1.0) - theta2 / T(8.0);
    *sinHalfOverTheta = T(0.5) - theta2 / T(48.0);
    return;
  }
  const T theta = sqrt(theta2);
  *cosHalf = cos(T(0.5) * theta);
  *sinHalfOverTheta = sin(T(0.5) * theta) / theta;
}

// r = (p_model − p_measured) / σ_p and 2·vec(q_arc · q_E · q_M⁻¹) / σ_r, the quaternion's sign
// chosen with a non-negative scalar part (the cost, 4 sin²(θ/2), is smooth through the flip).
// The arc's rotation by Rodrigues with the same smooth factors as its translation:
//   R = I + sinθ/θ · [w]× + (1 − cos θ)/θ² · [w]×²,  w = (−b, a, 0);
// its quaternion (cos(θ/2), sin(θ/2)/θ · w).
template <typename T>
void Residual(const T& a, const T& b, const FitData& d, T r[6]) {
  T w[3], t[3];
  ArcEnd(a, b, T(d.length_mm), w, t);
  const T theta2 = a * a + b * b;
  T versine, sine;
  ArcFactors(theta2, &versine, &sine);
  Eigen::Matrix<T, 3, 3> skew;
  skew << T(0.0), -w[2], w[1], w[2], T(0.0), -w[0], -w[1], w[0], T(0.0);
  const Eigen::Matrix<T, 3, 3> rotation =
      Eigen::Matrix<T, 3, 3>::Identity() + sine * skew + versine * skew * skew;
  const Eigen::Matrix<T, 3, 1> tip = rotation * d.tipOnEnd.cast<T>() +
                                     Eigen::Matrix<T, 3, 1>(t[0], t[1], t[2]) -
                                     d.measuredTip.cast<T>();
  for (int i = 0; i < 3; ++i) r[i] = tip[i] * T(d.positionWeight);

  T cosHalf, sinHalfOverTheta;
  HalfAngleFactors(theta2, &cosHalf, &sinHalfOverTheta);
  const Eigen::Matrix<T, 3, 1> arcVector(sinHalfOverTheta * w[0], sinHalfOverTheta * w[1],
                                         sinHalfOverTheta * w[2]);
  const Eigen::Matrix<T, 3, 1> cv = d.endFromMeasured.vec().cast<T>();
  const T cw(d.endFromMeasured.w());
  T errorW = cosHalf * cw - arcVector.dot(cv);
  Eigen::Matrix<T, 3, 1> errorVector = cosHalf * cv + cw * arcVector + arcVector.cross(cv);
  const T scale(errorW < T(0.0) ? -2.0 * d.rotationWeight : 2.0 * d.rotationWeight);
  for (int i = 0; i < 3; ++i) r[3 + i] = scale * errorVector[i];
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

Eigen::Vector2d Lower(const TipModelFitSettings& settings) {
  return {settings.minimum.a_rad - kRangeMargin_rad, settings.minimum.b_rad - kRangeMargin_rad};
}
Eigen::Vector2d Upper(const TipModelFitSettings& settings) {
  return {settings.maximum.a_rad + kRangeMargin_rad, settings.maximum.b_rad + kRangeMargin_rad};
}

Eigen::Vector2d Clamped(const TipModelFitSettings& settings, const Eigen::Vector2d& x) {
  return x.cwiseMax(Lower(settings)).cwiseMin(Upper(settings));
}

Rigid3 BendBaseToTracker(const TipModelFitSettings& settings, const Rigid3& shaftToTracker) {
  return shaftToTracker * settings.model.bendBaseToShaft;
}

FitData MakeFitData(const TipModelFitSettings& settings, const Rigid3& measuredTipToBendBase,
                    const FitNoise& noise) {
  FitData d;
  d.tipOnEnd = settings.model.tipToBendEnd.translation();
  d.measuredTip = measuredTipToBendBase.translation();
  d.endFromMeasured = Eigen::Quaterniond(settings.model.tipToBendEnd.linear()) *
                      Eigen::Quaterniond(measuredTipToBendBase.linear()).conjugate();
  d.length_mm = settings.model.length_mm;
  d.positionWeight = std::sqrt(3.0) / noise.position_mm;
  d.rotationWeight = std::sqrt(3.0) / (noise.rotation_deg * M_PI / 180.0);
  return d;
}

struct Descent {
  Eigen::Vector2d x;
  double cost = 0.0;
  int iterations = 0;
};

Descent Descend(const TipModelFitSettings& settings, const FitData& d,
                const Eigen::Vector2d& start) {
  Descent best{Clamped(settings, start), 0.0, 0};
  Vector6 r;
  Jacobian jacobian;
  best.cost = Evaluate(best.x, d, &r, &jacobian);
  double damping = 1e-6;
  for (; best.iterations < settings.maxIterations && damping < 1e8; ++best.iterations) {
    const Eigen::Matrix2d normal = jacobian.transpose() * jacobian;
    const Eigen::Matrix2d damped = normal +
                                   damping * Eigen::Matrix2d(normal.diagonal().asDiagonal()) +
                                   1e-12 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d next =
        Clamped(settings, best.x - damped.ldlt().solve(jacobian.transpose() * r));
    // Below this the cost changes only by rounding: converged (1e-11 rad is 1e-9 mm at 100 mm).
    if ((next - best.x).norm() < kConverged_rad) break;
    Vector6 nextR;
    Jacobian nextJacobian;
    const double nextCost = Evaluate(next, d, &nextR, &nextJacobian);
    if (nextCost > best.cost) {
      damping *= 10.0;
      continue;
    }
    best.x = next;
    best.cost = nextCost;
    r = nextR;
    jacobian = nextJacobian;
    damping = std::max(1e-9, damping / 10.0);
  }
  return best;
}

void Finish(const TipModelFitSettings& settings, const FitData& d, const Rigid3& shaftToTracker,
            const Rigid3& tipToTracker, const Descent& descent, TipModelFit* fit) {
  Vector6 r;
  Jacobian jacobian;
  fit->chiSquare = Evaluate(descent.x, d, &r, &jacobian);
  fit->rotationChiSquare = r.tail<3>().squaredNorm();
  fit->information = jacobian.transpose() * jacobian;
  fit->bending = {descent.x[0], descent.x[1]};
  fit->iterations = descent.iterations;
  const Eigen::Vector2d lower = Lower(settings), upper = Upper(settings);
  fit->onRangeEdge = ((descent.x - lower).cwiseAbs().minCoeff() < kOnEdge_rad) ||
                     ((upper - descent.x).cwiseAbs().minCoeff() < kOnEdge_rad);
  fit->tipModelToTracker = shaftToTracker * TipToShaftOf(settings.model, fit->bending);
  fit->residual_mm = (fit->tipModelToTracker.translation() - tipToTracker.translation()).norm();
  fit->residual_deg =
      RotationAngle(fit->tipModelToTracker.linear().transpose() * tipToTracker.linear()) * 180.0 /
      M_PI;
}

Rigid3 MeasuredTipToBendBase(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                             const Rigid3& tipToTracker) {
  return BendBaseToTracker(settings, shaftToTracker).inverse() * tipToTracker;
}

}  // namespace

bool BendingBeyondRange(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                        const Rigid3& tipToTracker, const FitNoise& noise,
                        double rotationChiSquareLimit) {
  const Rigid3 measured = MeasuredTipToBendBase(settings, shaftToTracker, tipToTracker);
  const Eigen::AngleAxisd arc(measured.linear() * settings.model.tipToBendEnd.linear().transpose());
  const Eigen::Vector3d w = arc.angle() * arc.axis();
  const double twistWeight = std::sqrt(3.0) / (noise.rotation_deg * M_PI / 180.0);
  if (w.z() * w.z() * twistWeight * twistWeight > rotationChiSquareLimit) return false;
  const Eigen::Vector2d bending(w.y(), -w.x());
  return (bending.array() < Lower(settings).array()).any() ||
         (bending.array() > Upper(settings).array()).any();
}

Bending BendingFromRotation(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                            const Rigid3& tipToTracker) {
  const Rigid3 measured = MeasuredTipToBendBase(settings, shaftToTracker, tipToTracker);
  const Eigen::AngleAxisd arc(measured.linear() * settings.model.tipToBendEnd.linear().transpose());
  const Eigen::Vector3d w = arc.angle() * arc.axis();
  return {w.y(), -w.x()};
}

Eigen::Matrix<double, 3, 2> TipPositionJacobian(const TipModelFitSettings& settings,
                                                const Rigid3& shaftToTracker,
                                                const Bending& bending) {
  const FitData d = MakeFitData(settings, Rigid3::Identity(), NoiseOf(settings));
  Vector6 r;
  Jacobian jacobian;
  Evaluate({bending.a_rad, bending.b_rad}, d, &r, &jacobian);
  return BendBaseToTracker(settings, shaftToTracker).linear() * jacobian.topRows<3>() /
         d.positionWeight;
}

void FitTipModel(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                 const Rigid3& tipToTracker, const Bending& start, TipModelFit* fit) {
  const FitData d = MakeFitData(
      settings, MeasuredTipToBendBase(settings, shaftToTracker, tipToTracker), NoiseOf(settings));
  Finish(settings, d, shaftToTracker, tipToTracker,
         Descend(settings, d, {start.a_rad, start.b_rad}), fit);
}

TipModelSearch::TipModelSearch(const TipModelFitSettings& settings) : settings_(settings) {
  const Eigen::Vector2d lower = Lower(settings), upper = Upper(settings);
  const double span = (upper - lower).maxCoeff();
  nodesPerAxis_ = std::clamp(int(std::ceil(span / kMaxStep_rad)) + 1, 2, kMaxNodesPerAxis);
  first_ = {lower[0], lower[1]};
  step_ = {(upper[0] - lower[0]) / (nodesPerAxis_ - 1),
           (upper[1] - lower[1]) / (nodesPerAxis_ - 1)};
  for (int i = 0; i < nodesPerAxis_; ++i) {
    for (int j = 0; j < nodesPerAxis_; ++j) {
      const Bending bending{first_.a_rad + i * step_.a_rad, first_.b_rad + j * step_.b_rad};
      const Rigid3 tipToBendBase =
          BendEndToBendBase(bending, settings.model.length_mm) * settings.model.tipToBendEnd;
      nodes_[std::size_t(i * nodesPerAxis_ + j)] = {tipToBendBase.translation(),
                                                    Eigen::Quaterniond(tipToBendBase.linear())};
    }
  }
}

int TipModelSearch::Starts(const Rigid3& tipToBendBase, const FitNoise& noise,
                           std::array<Bending, kMaxStarts>* starts) const {
  // The node costs, as the residual's: |Δp|²/σ_p² + 4 (1 − (q_node · q_M)²)/σ_r².
  const FitData d = MakeFitData(settings_, tipToBendBase, noise);
  const Eigen::Quaterniond measured(tipToBendBase.linear());
  const int n = nodesPerAxis_;
  std::array<double, kMaxNodesPerAxis * kMaxNodesPerAxis> cost;
  for (int k = 0; k < n * n; ++k) {
    const Node& node = nodes_[std::size_t(k)];
    const double dot = node.rotation.coeffs().dot(measured.coeffs());
    cost[std::size_t(k)] =
        (node.position_mm - d.measuredTip).squaredNorm() * d.positionWeight * d.positionWeight +
        4.0 * (1.0 - dot * dot) * d.rotationWeight * d.rotationWeight;
  }
  // The nodes no neighbour undercuts, lowest first.
  std::array<double, kMaxStarts> startCost;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double c = cost[std::size_t(i * n + j)];
      bool minimum = true;
      for (int di = -1; di <= 1 && minimum; ++di) {
        for (int dj = -1; dj <= 1 && minimum; ++dj) {
          const int ni = i + di, nj = j + dj;
          if ((di || dj) && ni >= 0 && nj >= 0 && ni < n && nj < n)
            minimum = cost[std::size_t(ni * n + nj)] >= c;
        }
      }
      if (!minimum) continue;
      int at = std::min(count, kMaxStarts - 1);
      if (count == kMaxStarts && c >= startCost[std::size_t(at)]) continue;
      for (; at > 0 && startCost[std::size_t(at - 1)] > c; --at) {
        startCost[std::size_t(at)] = startCost[std::size_t(at - 1)];
        (*starts)[std::size_t(at)] = (*starts)[std::size_t(at - 1)];
      }
      startCost[std::size_t(at)] = c;
      (*starts)[std::size_t(at)] = {first_.a_rad + i * step_.a_rad, first_.b_rad + j * step_.b_rad};
      count = std::min(count + 1, kMaxStarts);
    }
  }
  return count;
}

void TipModelSearch::Fit(const Rigid3& shaftToTracker, const Rigid3& tipToTracker,
                         const Bending* warm, TipModelFit* fit) const {
  Fit(shaftToTracker, tipToTracker, warm, NoiseOf(settings_), fit);
}

void TipModelSearch::Fit(const Rigid3& shaftToTracker, const Rigid3& tipToTracker,
                         const Bending* warm, const FitNoise& noise, TipModelFit* fit) const {
  const Rigid3 measured = MeasuredTipToBendBase(settings_, shaftToTracker, tipToTracker);
  const FitData d = MakeFitData(settings_, measured, noise);
  std::array<Bending, kMaxStarts> starts;
  const int count = Starts(measured, noise, &starts);
  Descent best;
  best.cost = std::numeric_limits<double>::infinity();
  std::array<Eigen::Vector2d, kMaxStarts + 1> found;
  int foundCount = 0;
  auto keepLower = [&](const Bending& start) {
    const Descent descent = Descend(settings_, d, {start.a_rad, start.b_rad});
    found[std::size_t(foundCount++)] = descent.x;
    if (descent.cost < best.cost) best = descent;
  };
  // A grid minimum within a step of a minimum already found is in its basin: not followed again.
  auto alreadyFound = [&](const Bending& start) {
    for (int k = 0; k < foundCount; ++k) {
      const Eigen::Vector2d off =
          (found[std::size_t(k)] - Eigen::Vector2d(start.a_rad, start.b_rad)).cwiseAbs();
      if (off[0] <= step_.a_rad && off[1] <= step_.b_rad) return true;
    }
    return false;
  };
  if (warm != nullptr) keepLower(*warm);
  for (int k = 0; k < count; ++k) {
    if (!alreadyFound(starts[std::size_t(k)])) keepLower(starts[std::size_t(k)]);
  }
  Finish(settings_, d, shaftToTracker, tipToTracker, best, fit);
}

}  // namespace emtrust
