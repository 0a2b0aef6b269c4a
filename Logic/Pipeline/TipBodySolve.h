#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Pipeline/HandEyeSolve.h"

namespace emtrust {

// The tip body's co-calibration (Feuerstein 2008, "Error Detection" and figure 5: the optical
// tip body is "co-calibrated to the tip sensor by another hand-eye calibration"):
//   TipBodyToTracker · TipToTipBody = EmBodyToTracker · EmTrackerToEmBody · TipToEmTracker,
// the shaft's equation with the tip body in the shaft body's place and the tip sensor in the
// shaft sensor's. So it is solved by the same solver, stations holding TipBodyToTracker as
// `shaftBodyToTracker` and TipToEmTracker as `shaftToEmTracker`; Y comes out again, and its
// difference from the calibration's Y checks both.
struct TipBodyResult {
  Rigid3 tipToTipBody = Rigid3::Identity();
  Rigid3 emTrackerToEmBody = Rigid3::Identity();  // Y as this recording gives it
  double residualRms_mm = 0.0;
  double residualRms_deg = 0.0;
  int stationsUsed = 0;
  // ‖t‖ and angle of Y_calibration⁻¹ · Y_this, when the calibration has a Y.
  std::optional<double> yDifference_mm;
  std::optional<double> yDifference_deg;
};

// The loop residual RMS a clean recording may show: 3 × √(2 σ_optical² + σ_EM²), the position
// noise of the two optical bodies and the sensor in the loop.
double TipBodyResidualLimit_mm(const HandEyeSolveSettings& settings);

// Solves TipToTipBody; throws InputError prefixed with `source` when the stations are too few
// or too alike (the hand-eye solver's reasons) or when the residual exceeds `maxResidual_mm`
// (a distorted field, a loose tip body, or the wrong recording).
TipBodyResult SolveTipBody(const std::vector<HandEyeStation>& stations,
                           const HandEyeSolveSettings& settings,
                           const std::optional<Rigid3>& calibrationY, double maxResidual_mm,
                           const std::string& source);

}  // namespace emtrust
