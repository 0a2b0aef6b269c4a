#include "Pipeline/HandEyeSolve.h"

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"

namespace emtrust {

HandEyeOptions MakeHandEyeOptions(const HandEyeSolveSettings& settings) {
  HandEyeOptions options;
  options.rotationWeight_mmPerDeg = settings.rotationWeight_mmPerDeg;
  options.refinement.noise.shaftBody = settings.opticalNoise;
  options.refinement.noise.emBody = settings.opticalNoise;
  options.refinement.noise.shaftSensor = settings.emNoise;
  return options;
}

HandEyeResult SolveHandEye(const std::vector<HandEyeStation>& stations,
                           const HandEyeSolveSettings& settings, const std::string& source) {
  try {
    return CalibrateHandEye(stations, MakeHandEyeOptions(settings));
  } catch (const InputError& error) {
    throw InputError(source + ": " + error.what());
  }
}

void WriteHandEyeResult(const HandEyeResult& result, const HandEyeSolveSettings& settings,
                        PlusConfiguration* configuration) {
  // Only what is set is written: the other calibrations already in the file stay as they are.
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = result.shaftToShaftBody;
  calibration.emTrackerToEmBody = result.emTrackerToEmBody;
  calibration.shaftToShaftBodyError_mm = result.residualRms_mm;
  calibration.emTrackerToEmBodyError_mm = result.residualRms_mm;
  calibration.distrustThreshold = result.distrustThreshold;
  calibration.rotationWeight_mmPerDeg = settings.rotationWeight_mmPerDeg;
  calibration.redundancyMethod = settings.redundancyMethod;
  calibration.maxPoseGap_s = settings.maxPoseGap_s;
  WriteCalibration(calibration, configuration);
}

}  // namespace emtrust
