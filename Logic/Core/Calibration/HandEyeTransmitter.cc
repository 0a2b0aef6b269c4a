#include "Core/Calibration/HandEyeTransmitter.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

const char* NameOf(TransmitterModel model) {
  switch (model) {
    case TransmitterModel::kAuto:
      return "auto";
    case TransmitterModel::kStatic:
      return "static";
    case TransmitterModel::kMoving:
      return "moving";
  }
  return "?";
}

EmBodySpread MeasureEmBodySpread(const std::vector<HandEyeStation>& stations) {
  EmBodySpread spread;
  if (stations.empty()) return spread;
  const double n = static_cast<double>(stations.size());
  // The chordal mean: argmin_R Σ ‖R − R_E,i‖²_F is the projection of Σ R_E,i onto SO(3).
  Eigen::Matrix4d sum = Eigen::Matrix4d::Zero();
  for (const HandEyeStation& s : stations) sum += s.emBodyToTracker.matrix() / n;
  spread.meanEmBodyToTracker = Orthonormalized(sum);
  const Rigid3& mean = spread.meanEmBodyToTracker;
  double sum_mm2 = 0.0, sum_deg2 = 0.0;
  for (const HandEyeStation& s : stations) {
    const double position_mm = (s.emBodyToTracker.translation() - mean.translation()).norm();
    const double rotation_deg = DegFromRad(
        RotationAngle(Eigen::Matrix3d(mean.linear().transpose() * s.emBodyToTracker.linear())));
    sum_mm2 += position_mm * position_mm;
    sum_deg2 += rotation_deg * rotation_deg;
    spread.maxPosition_mm = std::max(spread.maxPosition_mm, position_mm);
    spread.maxRotation_deg = std::max(spread.maxRotation_deg, rotation_deg);
  }
  spread.rmsPosition_mm = std::sqrt(sum_mm2 / n);
  spread.rmsRotation_deg = std::sqrt(sum_deg2 / n);
  return spread;
}

bool LooksStatic(const EmBodySpread& spread, const TrackerNoise& opticalNoise) {
  return opticalNoise.position_mm > 0.0 && opticalNoise.rotation_deg > 0.0 &&
         spread.rmsPosition_mm <= kStaticRmsFactor * opticalNoise.position_mm &&
         spread.rmsRotation_deg <= kStaticRmsFactor * opticalNoise.rotation_deg &&
         spread.maxPosition_mm <= kStaticMaxFactor * opticalNoise.position_mm &&
         spread.maxRotation_deg <= kStaticMaxFactor * opticalNoise.rotation_deg;
}

}  // namespace emtrust
