#include "Core/Calibration/UltrasoundAccuracy.h"

#include <algorithm>
#include <cmath>

#include "Core/Geometry/InputError.h"

namespace emtrust {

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
