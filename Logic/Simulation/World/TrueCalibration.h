#pragma once

#include "IO/Config/CalibrationFile.h"
#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// PLUS device ids under which the true time offsets are written (LocalTimeOffsetSec = −latency).
inline constexpr const char* kOpticalDeviceId = "OpticalTrackerDevice";
inline constexpr const char* kEmDeviceId = "EmTrackerDevice";
inline constexpr const char* kUltrasoundDeviceId = "UltrasoundDevice";

// The distrust δ (eq. 2, weight 3 mm/°) that pure tracker noise exceeds with probability
// `falseAlarmRate`: the (1 − rate) quantile of δ over `samples` shaft poses drawn over the
// working volume, each measured with the configured optical noise on both bodies and the EM
// noise on the shaft sensor, through the true X and Y. A fixed internal seed makes it a
// property of the configuration, not of a run.
double NoiseDistrustThreshold(const WorldConfig& config, double falseAlarmRate,
                              int samples = 20000);

// Every true calibration of the setup: X, Y, the tip axis, ImageToTip, the camera, and the
// noise-derived threshold.
EMTrustCalibration TrueCalibration(const WorldConfig& config, double falseAlarmRate);

// TrueCalibration written into `configuration`, with the devices' LocalTimeOffsetSec.
void WriteTrueCalibration(const WorldConfig& config, double falseAlarmRate,
                          PlusConfiguration* configuration);

}  // namespace emtrust::world
