#include "Pipeline/TipBodySolve.h"

#include <cmath>

#include "Core/Geometry/InputError.h"

namespace emtrust {

double TipBodyResidualLimit_mm(const HandEyeSolveSettings& settings) {
  const double optical_mm = settings.opticalNoise.position_mm;
  const double em_mm = settings.emNoise.position_mm;
  return 3.0 * std::sqrt(2.0 * optical_mm * optical_mm + em_mm * em_mm);
}

TipBodyResult SolveTipBody(const std::vector<HandEyeStation>& stations,
                           const HandEyeSolveSettings& settings,
                           const std::optional<Rigid3>& calibrationY, double maxResidual_mm,
                           const std::string& source) {
  const HandEyeResult handEye = SolveHandEye(stations, settings, source);
  if (!(handEye.residualRms_mm <= maxResidual_mm)) {
    throw InputError(source, "TipBodyToTracker, TipToEmTracker",
                     "a recording in a clean field (loop residual RMS at most " +
                         std::to_string(maxResidual_mm) + " mm)",
                     "a residual RMS of " + std::to_string(handEye.residualRms_mm) +
                         " mm: metal near the tip, a loose tip body or another recording");
  }
  TipBodyResult result;
  result.tipToTipBody = handEye.shaftToShaftBody;
  result.emTrackerToEmBody = handEye.emTrackerToEmBody;
  result.residualRms_mm = handEye.residualRms_mm;
  result.residualRms_deg = handEye.residualRms_deg;
  result.stationsUsed = handEye.stationsUsed;
  if (calibrationY) {
    const Rigid3 difference = calibrationY->inverse() * handEye.emTrackerToEmBody;
    result.yDifference_mm = difference.translation().norm();
    result.yDifference_deg = DegFromRad(RotationAngle(difference));
  }
  return result;
}

}  // namespace emtrust
