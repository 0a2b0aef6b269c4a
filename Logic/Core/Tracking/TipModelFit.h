#pragma once

#include <Eigen/Core>

#include "Core/Geometry/BendingModel.h"

namespace emtrust {

// What the nearest-bending search needs: the calibrated model, the range its sweep covered,
// and the noise of a tip pose against the model (per pose, as RMS of the position's and the
// rotation's size; each of the three axes carries a third of the square).
struct TipModelFitSettings {
  BendingModel model;
  Bending minimum{-1.0, -1.0};
  Bending maximum{1.0, 1.0};
  double noise_mm = 2.0;
  double noise_deg = 0.7;
  int maxIterations = 20;
};

// The reachable tip pose nearest to a measured one.
struct TipModelFit {
  Bending bending;
  Rigid3 tipModelToTracker = Rigid3::Identity();
  // The part of the measured pose no bending explains: its position's and rotation's size.
  double residual_mm = 0.0;
  double residual_deg = 0.0;
  // The weighted squared residual (noise units, ~4 degrees of freedom on clean data) and the
  // information about the bending it came from (JᵀJ in noise units, rad⁻²).
  double chiSquare = 0.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  int iterations = 0;
};

// The bending the model needs to come nearest to `tipToTracker` from the shaft at
// `shaftToTracker` (Feuerstein et al., IEEE TMI 2009: a tip pose no bending can reach is in
// error): Gauss–Newton with Levenberg damping over the two parameters, the position and rotation
// residuals weighted by the stated noise, the steps held inside the calibrated range (with 5°
// to spare), from `start`. Exact derivatives by dual numbers; allocates nothing.
void FitTipModel(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                 const Rigid3& tipToTracker, const Bending& start, TipModelFit* fit);

// A start without a previous sample: the bending whose rotation alone matches the measured one
// (the arc's rotation vector is (−b, a, 0) in the base frame), inside the range.
Bending BendingFromRotation(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                            const Rigid3& tipToTracker);

}  // namespace emtrust
