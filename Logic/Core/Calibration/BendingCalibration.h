#pragma once

#include <vector>

#include "Core/Geometry/BendingModel.h"

namespace emtrust {

struct BendingCalibrationOptions {
  // The relative pose of two EM sensors carries both sensors' noise: √2 × the paper's 3D
  // Guidance figures (1.4 mm, 0.5°).
  double positionNoise_mm = 1.98;
  double rotationNoise_deg = 0.71;
  int minimumSamples = 50;
  // Each bending parameter must be swept at least this far to each side of straight.
  double minimumSweep_deg = 10.0;
  // The fit is refused when its residual RMS exceeds this many times the stated noise.
  double maximumResidualFactor = 3.0;
  int maxIterations = 200;
};

struct BendingCalibrationResult {
  BendingModel model;           // canonical
  std::vector<Bending> fitted;  // per sample
  double residualRms_mm = 0.0;
  double residualRms_deg = 0.0;
  // What of the position residual the stated noise does not explain (RMS, mm): the model's own
  // error, since a transducer is never exactly one arc. Noise alone leaves residual² ≈ σ²: the
  // bending is fixed by the rotation, and takes almost nothing of the position's noise
  // (measured on the simulator's arc, where the model is exact: 1.95 mm of 1.98 mm).
  double modelError_mm = 0.0;
  Bending minimum;  // the range of bending the sweep covered
  Bending maximum;
  int samples = 0;
};

// Calibrates the bending model from TipToShaft poses (ShaftToEmTracker⁻¹ · TipToEmTracker) of a
// sweep in a clean field: a closed-form start — the mean rotation as the straight tip, the
// rotation vectors of the others about it lying in the plane normal to the section's axis
// (its normal by SVD), the bendings from them, and the translations (base, length, end) linear
// given the rotations, for both senses of the axis — then all parameters and every sample's
// bending jointly by Levenberg–Marquardt (Ceres), weighted by the stated noise; the straight
// pose, which a section shows only weakly, is held at the sweep's mean unless freeing it fits
// better beyond chance (a likelihood-ratio test). Throws
// InputError (field "samples") for too few samples, a sweep that does not bend both ways in both
// parameters, or a residual that says the model does not fit.
BendingCalibrationResult CalibrateBending(const std::vector<Rigid3>& tipToShaft,
                                          const BendingCalibrationOptions& options = {});

}  // namespace emtrust
