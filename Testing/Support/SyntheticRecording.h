#pragma once

#include <string>
#include <vector>

#include "Core/Tracking/TransformStatus.h"
#include "Support/SyntheticDistortion.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {

// One frame of a synthetic magneto-optic recording: what the trackers report, and the truth.
struct SyntheticFrame {
  double time_s = 0.0;
  HandEyeStation measured;  // ShaftBodyToTracker, EmBodyToTracker, ShaftToEmTracker
  Rigid3 tipToEmTracker = Rigid3::Identity();  // measured
  TransformStatus shaftBodyStatus = TransformStatus::kOk;
  TransformStatus emBodyStatus = TransformStatus::kOk;
  TransformStatus shaftStatus = TransformStatus::kOk;
  TransformStatus tipStatus = TransformStatus::kOk;
  Rigid3 shaftTrueToTracker = Rigid3::Identity();
  Rigid3 tipTrueToTracker = Rigid3::Identity();
  double tipError_mm = 0.0;         // measured vs true tip position
  std::string distortion = "none";  // "none", "static" or "dynamic"
};

// Hand-eye calibration recording: `stations` frames one second apart, the transducer held at
// distinct orientations (up to `maxRotation_rad` from the reference) over the working volume,
// no distortion.
std::vector<SyntheticFrame> MakeCalibrationFrames(const SyntheticSetup& setup, Random& random,
                                                  int stations, double maxRotation_rad);

// Freehand recording at `rate_Hz`: a smooth sweep through the working volume with the tip
// bending, in 10 s segments that cycle through no metal, a static plate-like source under the
// volume, and a rod-like source that approaches the transducer and leaves again; every 15 s the
// shaft body is out of the optical tracker's view for half a second.
std::vector<SyntheticFrame> MakeFreehandFrames(const SyntheticSetup& setup, Random& random,
                                               double duration_s, double rate_Hz);

}  // namespace emtrust::testing
