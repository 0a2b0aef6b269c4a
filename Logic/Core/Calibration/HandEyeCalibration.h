#pragma once

#include <vector>

#include "Core/Calibration/HandEyeClosedForm.h"
#include "Core/Calibration/HandEyeRefinement.h"
#include "Core/Calibration/HandEyeStation.h"
#include "Core/Calibration/HandEyeTransmitter.h"
#include "Core/Tracking/Distrust.h"

namespace emtrust {

struct HandEyeOptions {
  DaniilidisOptions closedForm;
  HandEyeRefinementOptions refinement;  // the trackers' stated noise weights the loop residuals
  double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg;  // of δ (eq. 2)
  RigidTolerance rigidTolerance;                                     // for the stations' poses
  // kAuto: kStatic when the measured EmBody poses agree within refinement.noise.emBody
  // (LooksStatic, HandEyeTransmitter.h), as when the transmitter stood still on the table; else
  // kMoving, the per-station model, which stays right when the table was bumped.
  TransmitterModel transmitter = TransmitterModel::kAuto;
};

struct HandEyeResult {
  Rigid3 shaftToShaftBody = Rigid3::Identity();   // X, refined
  Rigid3 emTrackerToEmBody = Rigid3::Identity();  // Y, refined
  // The paper's δ_thresh: the largest distrust δ (eq. 2) over the stations after refinement.
  double distrustThreshold = 0.0;
  std::vector<Distrust> stationResiduals;  // loop of eq. 1 per station, after refinement
  double residualRms_mm = 0.0;             // RMS over the stations of ‖t_δ‖
  double residualRms_deg = 0.0;            // RMS over the stations of angle(R_δ)
  int stationsUsed = 0;
  HandEyeClosedForm closedForm;  // the start: X, Y, motions used and dropped, axis spread
  HandEyeRefinement refinement;  // loop cost before and after, iterations; E if static
  TransmitterModel transmitterUsed = TransmitterModel::kMoving;  // never kAuto
  EmBodySpread emBodySpread;  // of the measured EmBodyToTracker, which kAuto decided on
};

// Hand-eye co-calibration of X = ShaftToShaftBody and Y = EmTrackerToEmBody (Feuerstein et al.
// 2008, "Hand-eye Calibration"): Daniilidis' closed form over all station pairs, Y given X,
// then joint Levenberg–Marquardt over all stations (RefineHandEye, or
// RefineHandEyeStaticTransmitter for a static transmitter; see HandEyeOptions::transmitter).
// The residuals and the distrust threshold use each station's own measured poses either way,
// as the online detector will see them. Errors are exceptions, never a silently
// poor result: InputError when a pose is not rigid (or NaN), when fewer than 3 stations are
// given, when fewer than 2 motions remain between the angle thresholds, or when the motions'
// rotation axes are nearly parallel. Motions near 0° and 180° are dropped and counted.
HandEyeResult CalibrateHandEye(const std::vector<HandEyeStation>& stations,
                               const HandEyeOptions& options = {});

}  // namespace emtrust
