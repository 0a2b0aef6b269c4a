#pragma once

#include <vector>

#include "Core/Calibration/SingleWallInitialisation.h"

namespace emtrust {

struct SingleWallOptions {
  int minimumObservations = 40;
  // Below this spread of the probe's orientations (largest angle from their mean) the wall is
  // seen from too few directions to separate the image's rotation from its pixel scaling.
  double minimumOrientationSpread_deg = 10.0;
  // Residuals beyond max(this many robust sigmas, minimumOutlier_mm) mark the observation an
  // outlier (a wrong line: a reverberation, the wire holder); outliers are dropped and the
  // solution refined again.
  double outlierSigmas = 4.0;
  double minimumOutlier_mm = 1.0;
  // Refused when the 1-sigma position uncertainty of an image corner in Tip, propagated from the
  // fit's covariance, exceeds this: the motion does not pin the calibration down.
  double maximumCornerUncertainty_mm = 2.0;
  int maxIterations = 200;
};

struct SingleWallResult {
  ScaledImagePose image;             // ImageToTip with the pixel sizes
  Plane wall;                        // in the reference frame
  SingleWallStart start;             // the linear start, for reporting
  std::vector<double> residuals_mm;  // per observation: RMS of its two points' wall distances
  std::vector<bool> inlier;          // per observation
  int inliers = 0;
  double residualRms_mm = 0.0;  // over the inliers' points
  double residualMax_mm = 0.0;
  double orientationSpread_deg = 0.0;
  double cornerUncertainty_mm = 0.0;  // largest 1-sigma corner position uncertainty in Tip
  int iterations = 0;
};

// Single-wall ultrasound calibration (Prager et al. 1998; the paper's "Ultrasound Calibration"
// with a nylon membrane): ImageToTip and the pixel sizes from B-scans of a plane, with the plane
// itself unknown. Minimises the wall distances of the lines' points by Levenberg–Marquardt
// (Ceres) from the linear start, with a Huber loss, then drops outliers and refines again.
// `imageCorners_px` are the corners whose uncertainty decides reliability (the image's extent).
// Throws InputError when there are fewer than minimumObservations, the orientations do not
// spread, the start fails, or the result is not determined (see SingleWallOptions).
SingleWallResult CalibrateSingleWall(const std::vector<SingleWallObservation>& observations,
                                     const Eigen::Vector2d& imageSize_px,
                                     const SingleWallOptions& options = {});

}  // namespace emtrust
