#pragma once

#include "IO/Config/CalibrationFile.h"

namespace emtrust {

// The tip axis, ultrasound, and camera parts of EMTrustCalibration (CalibrationFile.h), read
// from and written to a PLUS configuration. Used by ReadCalibration and WriteCalibration.
void ReadCalibrationExtras(const PlusConfiguration& configuration, EMTrustCalibration* calibration);
void WriteCalibrationExtras(const EMTrustCalibration& calibration,
                            PlusConfiguration* configuration);

}  // namespace emtrust
