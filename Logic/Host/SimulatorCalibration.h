#pragma once

#include <string>

#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// The project's simulator device set (PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml).
std::string DefaultSimulatorConfig();

// The simulator's true calibration of the device set `simulatorConfig` (X, Y, tip axis,
// ImageToTip, camera, the devices' LocalTimeOffsetSec, and the threshold that pure tracker noise
// exceeds in 1 % of samples), as `emtrust simulate --truth-calibration` writes it: what a host
// runs with when it runs the simulator and was given no calibration.
PlusConfiguration SimulatorCalibration(const std::string& simulatorConfig);

}  // namespace emtrust
