#pragma once

#include <string>
#include <vector>

#include "Core/Calibration/HandEyeCalibration.h"
#include "Core/Tracking/RedundancyCorrection.h"
#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// The hand-eye co-calibration as every front end runs it (`emtrust calibrate handeye`, the
// host's guided capture): the trackers' stated noise becomes the solver's options, and the
// result goes into a PLUS configuration with the settings the online detector reads with it.
struct HandEyeSolveSettings {
  double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg;  // w of δ (eq. 2)
  TrackerNoise opticalNoise = kPaperOpticalNoise;                    // per body
  TrackerNoise emNoise = kPaperEmNoise;
  // Stored beside the result for the online detector; they do not change the solve.
  RedundancyMethod redundancyMethod = RedundancyMethod::kPaper;
  double maxPoseGap_s = 0.1;
};

// The solver's options: the optical noise on both bodies, the EM noise on the shaft sensor,
// the rotation weight of the residuals and threshold.
HandEyeOptions MakeHandEyeOptions(const HandEyeSolveSettings& settings);

// CalibrateHandEye with MakeHandEyeOptions; its InputError comes back prefixed with `source`
// (the recording, or "hand-eye capture"), so the reason names where the stations came from.
HandEyeResult SolveHandEye(const std::vector<HandEyeStation>& stations,
                           const HandEyeSolveSettings& settings, const std::string& source);

// Writes X, Y, their errors (the residual RMS in mm), the distrust threshold, and the settings'
// rotation weight, redundancy method and maximum pose gap into EMTrust's calibration in
// `configuration`, keeping everything else in it (tip axis, ImageToTip, camera, devices).
void WriteHandEyeResult(const HandEyeResult& result, const HandEyeSolveSettings& settings,
                        PlusConfiguration* configuration);

}  // namespace emtrust
