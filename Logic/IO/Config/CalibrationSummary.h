#pragma once

#include <string>
#include <vector>

#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// One calibration as a panel shows it: its name, and its value in words and numbers (a matrix as
// four lines of four numbers, rotation to 4 decimals and translation in mm to 2), or
// "not calibrated". Value lines stay within about 32 characters, for a docked panel.
struct CalibrationItem {
  std::string name;
  std::string value;
  bool calibrated = false;
};

inline constexpr const char* kNotCalibrated = "not calibrated";

// What a calibration file holds (ARCHITECTURE §1's calibration results), in this order: X and Y
// with their errors, the distrust threshold, rotation weight, redundancy method and largest pose
// gap, the tip axis b and d, ImageToTip with its pixel size, the camera's intrinsics and
// distortion, CameraToLapBody and TelescopeToLapBody, then each device's LocalTimeOffsetSec
// ("Time offset <device id>").
// Throws InputError as ReadCalibration does for a calibration that is present but invalid.
std::vector<CalibrationItem> SummarizeCalibration(const PlusConfiguration& configuration);

// A 4×4 matrix as four lines (" 0.3600  0.4800 -0.8000    12.00").
std::string MatrixLines(const Eigen::Matrix4d& matrix);

}  // namespace emtrust
