#pragma once

#include <string>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// The tip estimator's noise and threshold, measured on a recording in a clean field (the
// bending sweep): the raw tip against the model from the shaft's optical pose leaves a residual
// of four of its six degrees of freedom, so the per-pose noise is the residual's RMS × √(6/4);
// the threshold on TipDistrust_mm is the quantile of the clean samples at 1 − falseAlarmRate.
struct TipDistrustCalibration {
  double noise_mm = 0.0;
  double noise_deg = 0.0;
  double threshold_mm = 0.0;
  long samples = 0;
};

// Throws InputError naming `sourceName` when fewer than 1 / falseAlarmRate samples (and at
// least 50) have the tip and the optical poses.
TipDistrustCalibration CalibrateTipDistrust(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            TipEstimatorSettings tip, double falseAlarmRate,
                                            const std::string& sourceName);

}  // namespace emtrust
