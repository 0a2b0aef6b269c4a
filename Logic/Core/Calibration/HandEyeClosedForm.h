#pragma once

#include <vector>

#include "Core/Calibration/DualQuaternion.h"
#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

// One relative motion of A X = X B between two stations i and j, X = ShaftToShaftBody:
// A = P_j⁻¹ P_i with P = EmBodyToTracker⁻¹ · ShaftBodyToTracker (the shaft body in the
// transmitter body's frame) and B = ShaftToEmTracker_j⁻¹ · ShaftToEmTracker_i. Either dual
// quaternion may carry either sign.
struct HandEyeMotion {
  DualQuaternion a;
  DualQuaternion b;
};

// The motions of all n(n−1)/2 station pairs.
std::vector<HandEyeMotion> StationMotions(const std::vector<HandEyeStation>& stations);

struct DaniilidisOptions {
  // A motion that hardly rotates has no screw axis to speak of; it is dropped.
  double minMotionAngle_deg = 2.0;
  // Near a half turn the scalar parts of a motion's quaternions are both near zero, so their
  // relative sign, which the equations need, can no longer be read from them; dropped too.
  double maxMotionAngle_deg = 175.0;
  // The closed form pairs at most this many stations, evenly spaced over the recording, since
  // the motions grow as n²: a minute of tracking at 40 Hz would give 2.9 million. It is only
  // the start of the refinement, which uses every station.
  int maxStationsForMotions = 100;
  // Least spread of the motions' rotation axes (see AxEqualsXbSolution::axisSpread_deg): with
  // all axes parallel, X's rotation about them and its translation along them are unobservable.
  double minAxisSpread_deg = 5.0;
};

struct AxEqualsXbSolution {
  Rigid3 x = Rigid3::Identity();
  int motionsUsed = 0;
  int motionsDroppedNearZero = 0;      // rotation below minMotionAngle_deg (in A or B)
  int motionsDroppedNearHalfTurn = 0;  // rotation above maxMotionAngle_deg (in A or B)
  // atan(s₂ / s₁) of the singular values of the stacked unit axes of A: about the RMS angle
  // of the axes from their principal direction; 0° when all are parallel, 45° when isotropic.
  double axisSpread_deg = 0.0;
};

// Daniilidis' closed form ("Hand-eye calibration using dual quaternions", IJRR 1999) over the
// given motions: each motion's quaternions are given the same sign of scalar part (screw
// congruence), translations are scaled to unit RMS so that millimetres do not outweigh the
// rotation rows, and X is the unit-norm, q·q' = 0 element of the two-dimensional null space
// of the stacked 6m×8 matrix. Throws InputError when fewer than two motions remain after
// dropping or when their axes spread less than `options.minAxisSpread_deg`.
AxEqualsXbSolution SolveAxEqualsXbDaniilidis(const std::vector<HandEyeMotion>& motions,
                                             const DaniilidisOptions& options = {});

// The axis spread (AxEqualsXbSolution::axisSpread_deg) of the motions between the stations
// that the closed form keeps (rotating between the options' angle thresholds), without solving:
// what SolveAxEqualsXbDaniilidis refuses below `options.minAxisSpread_deg`, for a guided capture
// to show while stations come in. 0 when no motion is kept.
double StationAxisSpread_deg(const std::vector<HandEyeStation>& stations,
                             const DaniilidisOptions& options = {});

// Y = EmTrackerToEmBody given X from the stations' P_i X = Y B_i: the rotation is the chordal
// L2 mean of the per-station R_Y,i = R_P,i R_X R_B,i⁻¹, and the translation the least-squares
// one given that rotation, mean(R_P,i x + p_i − R_Y b_i).
Rigid3 SolveYGivenX(const std::vector<HandEyeStation>& stations, const Rigid3& shaftToShaftBody);

struct HandEyeClosedForm {
  Rigid3 shaftToShaftBody = Rigid3::Identity();
  Rigid3 emTrackerToEmBody = Rigid3::Identity();
  AxEqualsXbSolution axEqualsXb;
};

// X by Daniilidis over all station pairs, then Y given X.
HandEyeClosedForm SolveHandEyeClosedForm(const std::vector<HandEyeStation>& stations,
                                         const DaniilidisOptions& options = {});

}  // namespace emtrust
