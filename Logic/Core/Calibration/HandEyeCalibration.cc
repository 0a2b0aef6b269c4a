#include "Core/Calibration/HandEyeCalibration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "Core/Calibration/HandEyeStaticRefinement.h"
#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

constexpr int kMinStations = 3;

void SetResiduals(const std::vector<HandEyeStation>& stations, double rotationWeight_mmPerDeg,
                  HandEyeResult* result) {
  double sum_mm2 = 0.0, sum_deg2 = 0.0;
  for (const HandEyeStation& s : stations) {
    const Rigid3 loop = DistrustLoop(result->shaftToShaftBody, result->emTrackerToEmBody,
                                     s.shaftBodyToTracker, s.emBodyToTracker, s.shaftToEmTracker);
    const Distrust distrust = DistrustOfLoop(loop, rotationWeight_mmPerDeg);
    result->stationResiduals.push_back(distrust);
    result->distrustThreshold = std::max(result->distrustThreshold, distrust.value);
    sum_mm2 += distrust.translation_mm * distrust.translation_mm;
    sum_deg2 += distrust.rotation_deg * distrust.rotation_deg;
  }
  result->residualRms_mm = std::sqrt(sum_mm2 / stations.size());
  result->residualRms_deg = std::sqrt(sum_deg2 / stations.size());
}

TransmitterModel ChosenModel(TransmitterModel requested, const EmBodySpread& spread,
                             const TrackerNoise& emBodyNoise) {
  if (requested != TransmitterModel::kAuto) return requested;
  return LooksStatic(spread, emBodyNoise) ? TransmitterModel::kStatic : TransmitterModel::kMoving;
}

}  // namespace

HandEyeResult CalibrateHandEye(const std::vector<HandEyeStation>& stations,
                               const HandEyeOptions& options) {
  const std::vector<HandEyeStation> checked = CheckedStations(stations, options.rigidTolerance);
  if (checked.size() < kMinStations) {
    throw InputError("hand-eye calibration", "stations",
                     "at least " + std::to_string(kMinStations) + " with distinct rotation axes",
                     std::to_string(checked.size()));
  }
  HandEyeResult result;
  result.stationsUsed = static_cast<int>(checked.size());
  result.closedForm = SolveHandEyeClosedForm(checked, options.closedForm);
  result.emBodySpread = MeasureEmBodySpread(checked);
  result.transmitterUsed =
      ChosenModel(options.transmitter, result.emBodySpread, options.refinement.noise.emBody);
  const Rigid3& x0 = result.closedForm.shaftToShaftBody;
  const Rigid3& y0 = result.closedForm.emTrackerToEmBody;
  result.refinement =
      result.transmitterUsed == TransmitterModel::kStatic
          ? RefineHandEyeStaticTransmitter(checked, x0, y0, result.emBodySpread.meanEmBodyToTracker,
                                           options.refinement)
          : RefineHandEye(checked, x0, y0, options.refinement);
  result.shaftToShaftBody = result.refinement.shaftToShaftBody;
  result.emTrackerToEmBody = result.refinement.emTrackerToEmBody;
  SetResiduals(checked, options.rotationWeight_mmPerDeg, &result);
  return result;
}

}  // namespace emtrust
