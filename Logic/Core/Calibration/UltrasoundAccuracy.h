#pragma once

#include <vector>

#include "Core/Calibration/SingleWallObservation.h"

namespace emtrust {

// One point target seen in a B-scan, for the accuracy check of an ultrasound calibration (the
// paper: a sensor tip in the water bath, segmented in 5 regions of the image from 4 poses not
// used for calibration).
struct PointTargetObservation {
  Rigid3 tipToReference = Rigid3::Identity();
  Eigen::Vector2d target_px = Eigen::Vector2d::Zero();             // where it was segmented
  Eigen::Vector3d targetInReference_mm = Eigen::Vector3d::Zero();  // where it really is
};

// Distances between where the calibration puts each segmented target and where it is, with the
// paper's figures: RMS, standard deviation and maximum (1.69, 0.51 and 2.39 mm there).
struct PointAccuracy {
  std::vector<double> errors_mm;
  double rms_mm = 0.0;
  double mean_mm = 0.0;
  double sd_mm = 0.0;  // of the distances (sample standard deviation)
  double max_mm = 0.0;
};

// How far the probe and the target may move within one hold (the probe held still while a
// target is imaged). The probe limits are several times the EM tracker's stated noise (1.4 mm,
// 0.5°), so its jitter does not split a hold, and far below the moves between the check's poses.
struct HoldTolerance {
  double target_mm = 3.0;
  double probe_mm = 5.0;
  double probe_deg = 3.0;
};

// Averages each run of consecutive observations in which neither the target nor the probe
// moved beyond `tolerance` from the run's first observation: the mean pixel, the mean probe
// pose (rotations averaged as sign-aligned quaternions) and the mean target position. The
// paper's check images each target from a held pose; averaging the frames of a hold keeps the
// tracker's per-sample noise from dominating the calibration's error.
std::vector<PointTargetObservation> AverageHolds(
    const std::vector<PointTargetObservation>& observations, const HoldTolerance& tolerance = {});

// Throws InputError when `targets` is empty.
PointAccuracy CheckPointTargets(const ScaledImagePose& imageToTip,
                                const std::vector<PointTargetObservation>& targets);

}  // namespace emtrust
