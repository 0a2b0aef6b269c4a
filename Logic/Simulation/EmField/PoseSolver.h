#pragma once

#include <Eigen/Core>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// How a pose solution went. The residual is what a real tracker reports as its quality number:
// metal makes the measured field matrix inconsistent with the free-space model.
// A sensor touching metal can leave `converged` false or the residual near one; callers should
// treat such a sample as a tracker would (invalid) rather than use the pose.
struct PoseFit {
  int iterations = 0;
  bool converged = false;         // ended by a step below 1e-7 mm and 1e-9 rad
  double relativeResidual = 0.0;  // ‖model − measured‖ / ‖measured‖ (Frobenius) at the solution
};

// The sensor pose whose free-space field matrix (FieldMatrix with an empty scene) best fits
// `fieldMatrix` in least squares, as the tracker computes it: Levenberg–Marquardt from
// `initialGuess` (the previous pose when tracking). Dipole tracking cannot tell t from −t
// (K(−t) = K(t)); the solution is the one in the transmitter's x > 0 hemisphere, where the
// working volume is. Steps are kept within a factor of two of the range the field strength
// implies. Allocates nothing.
Rigid3 SolvePose(const Eigen::Matrix3d& fieldMatrix, const Rigid3& initialGuess,
                 PoseFit* fit = nullptr);

}  // namespace emtrust
