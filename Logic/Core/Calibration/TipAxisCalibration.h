#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "Core/Calibration/CircleFit.h"

namespace emtrust {

struct TipAxisOptions {
  CircleFitOptions circleFit;
  // Each turn must cover this much of its circle: a short arc leaves the centre, and with it
  // the axis, poorly determined.
  double minArc_deg = 270.0;
  // The two circles' centres must lie this far apart along the axis: the axis is the line
  // through them.
  double minCentreSeparation_mm = 5.0;
  // Each circle's plane must be this close to perpendicular to the axis through the centres;
  // more means the cylinder wobbled or the two turns are not about the same axis.
  double maxNormalTilt_deg = 5.0;
};

// The rigid tip's axis in Tip (sensor) coordinates as the paper stores it ("Transducer Tip
// Axis Calibration"): b, the axis point closest to the Tip origin, and the unit direction d
// towards the tip's end.
struct TipAxisCalibrationResult {
  Eigen::Vector3d base_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Circle3 first;                // the first turn
  Circle3 second;               // the turn with the cylinder flipped
  double normalTilt_deg = 0.0;  // largest angle between a circle's normal and d
  double residualRms_mm = 0.0;  // RMS distance of both circles' inliers from their circle
};

// Estimates the tip axis from the calibration cylinder's sensor positions in Tip coordinates,
// one set per full turn (the second with the cylinder flipped end for end): each circle is fitted
// robustly (FitCircle3) and the axis is the line through both centres, which lie on it whatever
// the sensor's offset in the cylinder. d's sign: away from `proximalPoint_mm` (a point known to
// lie behind the tip, such as the shaft sensor's origin in Tip coordinates), else along the Tip
// sensor's +z. Throws InputError naming the turn and the reason when a turn has too few points
// or too little arc, when the centres are too close to define a line (one circle only), or when
// a circle's plane is tilted against that line.
TipAxisCalibrationResult CalibrateTipAxis(
    const std::vector<Eigen::Vector3d>& firstTurn_mm,
    const std::vector<Eigen::Vector3d>& secondTurn_mm,
    const std::optional<Eigen::Vector3d>& proximalPoint_mm = std::nullopt,
    const TipAxisOptions& options = {});

}  // namespace emtrust
