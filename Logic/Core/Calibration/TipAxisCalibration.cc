#include "Core/Calibration/TipAxisCalibration.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/RigidTransform.h"

namespace emtrust {
namespace {

Circle3 FitTurn(const std::vector<Eigen::Vector3d>& points, const char* source,
                const TipAxisOptions& options) {
  const Circle3 circle = FitCircle3(points, source, options.circleFit);
  if (circle.arc_deg < options.minArc_deg) {
    throw InputError(source, "arc", "at least " + std::to_string(options.minArc_deg) + " deg",
                     std::to_string(circle.arc_deg) + " deg");
  }
  return circle;
}

double TiltFrom_deg(const Eigen::Vector3d& normal, const Eigen::Vector3d& direction) {
  return DegFromRad(std::acos(std::min(1.0, std::abs(normal.dot(direction)))));
}

}  // namespace

TipAxisCalibrationResult CalibrateTipAxis(const std::vector<Eigen::Vector3d>& firstTurn_mm,
                                          const std::vector<Eigen::Vector3d>& secondTurn_mm,
                                          const std::optional<Eigen::Vector3d>& proximalPoint_mm,
                                          const TipAxisOptions& options) {
  TipAxisCalibrationResult result;
  result.first = FitTurn(firstTurn_mm, "tip axis: first turn", options);
  result.second = FitTurn(secondTurn_mm, "tip axis: second (flipped) turn", options);
  const Eigen::Vector3d separation = result.second.centre_mm - result.first.centre_mm;
  if (separation.norm() < options.minCentreSeparation_mm) {
    throw InputError("tip axis", "circle centres",
                     "two circles at least " + std::to_string(options.minCentreSeparation_mm) +
                         " mm apart along the axis (turn the cylinder flipped)",
                     "centres " + std::to_string(separation.norm()) + " mm apart");
  }
  Eigen::Vector3d d = separation.normalized();
  const Eigen::Vector3d reference =
      proximalPoint_mm ? Eigen::Vector3d(result.first.centre_mm - *proximalPoint_mm)
                       : Eigen::Vector3d::UnitZ();
  if (d.dot(reference) < 0.0) d = -d;
  result.normalTilt_deg =
      std::max(TiltFrom_deg(result.first.normal, d), TiltFrom_deg(result.second.normal, d));
  if (result.normalTilt_deg > options.maxNormalTilt_deg) {
    throw InputError("tip axis", "circle planes",
                     "perpendicular to the line through their centres within " +
                         std::to_string(options.maxNormalTilt_deg) + " deg",
                     std::to_string(result.normalTilt_deg) + " deg");
  }
  result.direction = d;
  // b: the foot of the perpendicular from the Tip origin onto the axis.
  const Eigen::Vector3d& c = result.first.centre_mm;
  result.base_mm = c - c.dot(d) * d;
  const double sum =
      result.first.residualRms_mm * result.first.residualRms_mm * result.first.inliers +
      result.second.residualRms_mm * result.second.residualRms_mm * result.second.inliers;
  result.residualRms_mm = std::sqrt(sum / double(result.first.inliers + result.second.inliers));
  return result;
}

}  // namespace emtrust
