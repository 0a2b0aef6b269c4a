#include "Core/Calibration/UltrasoundAccuracy.h"

#include <algorithm>
#include <cmath>

#include "Core/Geometry/InputError.h"

namespace emtrust {

namespace {

PointTargetObservation Mean(std::vector<PointTargetObservation>::const_iterator begin,
                            std::vector<PointTargetObservation>::const_iterator end) {
  const double n = static_cast<double>(end - begin);
  const Eigen::Quaterniond first(begin->tipToReference.linear());
  Eigen::Vector4d quaternions = Eigen::Vector4d::Zero();
  PointTargetObservation mean;
  mean.targetInReference_mm.setZero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (auto it = begin; it != end; ++it) {
    const Eigen::Quaterniond q(it->tipToReference.linear());
    quaternions += (q.dot(first) < 0 ? -1.0 : 1.0) * q.coeffs();
    position += it->tipToReference.translation() / n;
    mean.target_px += it->target_px / n;
    mean.targetInReference_mm += it->targetInReference_mm / n;
  }
  mean.tipToReference = Rigid3::Identity();
  mean.tipToReference.linear() =
      Eigen::Quaterniond(Eigen::Vector4d(quaternions.normalized())).toRotationMatrix();
  mean.tipToReference.translation() = position;
  return mean;
}

bool SameHold(const PointTargetObservation& first, const PointTargetObservation& next,
              const HoldTolerance& tolerance) {
  constexpr double kDegreesPerRadian = 57.29577951308232;
  return (next.targetInReference_mm - first.targetInReference_mm).norm() <= tolerance.target_mm &&
         (next.tipToReference.translation() - first.tipToReference.translation()).norm() <=
             tolerance.probe_mm &&
         RotationAngle(first.tipToReference.linear().transpose() * next.tipToReference.linear()) *
                 kDegreesPerRadian <=
             tolerance.probe_deg;
}

}  // namespace

std::vector<PointTargetObservation> AverageHolds(
    const std::vector<PointTargetObservation>& observations, const HoldTolerance& tolerance) {
  std::vector<PointTargetObservation> holds;
  auto begin = observations.begin();
  while (begin != observations.end()) {
    auto end = begin + 1;
    while (end != observations.end() && SameHold(*begin, *end, tolerance)) ++end;
    holds.push_back(Mean(begin, end));
    begin = end;
  }
  return holds;
}

PointAccuracy CheckPointTargets(const ScaledImagePose& imageToTip,
                                const std::vector<PointTargetObservation>& targets) {
  if (targets.empty()) {
    throw InputError("ultrasound accuracy check", "targets", "at least one segmented target",
                     "none");
  }
  PointAccuracy accuracy;
  double sum = 0.0, sumOfSquares = 0.0;
  for (const PointTargetObservation& target : targets) {
    const Eigen::Vector3d placed = target.tipToReference * imageToTip.PixelToTip(target.target_px);
    const double error = (placed - target.targetInReference_mm).norm();
    accuracy.errors_mm.push_back(error);
    sum += error;
    sumOfSquares += error * error;
    accuracy.max_mm = std::max(accuracy.max_mm, error);
  }
  const double n = static_cast<double>(targets.size());
  accuracy.rms_mm = std::sqrt(sumOfSquares / n);
  accuracy.mean_mm = sum / n;
  accuracy.sd_mm =
      n > 1 ? std::sqrt(
                  std::max(0.0, (sumOfSquares - n * accuracy.mean_mm * accuracy.mean_mm) / (n - 1)))
            : 0.0;
  return accuracy;
}

}  // namespace emtrust
