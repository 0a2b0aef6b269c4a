#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/TipEstimator.h"
#include "EvaluateOverlay.h"
#include "IO/Config/CalibrationFile.h"
#include "Report/RecordingEvaluation.h"

namespace emtrust::cli {

// What `emtrust evaluate` evaluates: each recording by the code `emtrust detect` runs, with the
// calibration's settings and the ground truth chosen, and its video (REC_Laparoscope.igs.mha)
// into Table 3 unless told not to.
struct RecordingsToEvaluate {
  std::vector<std::string> paths;
  const EMTrustCalibration* calibration = nullptr;
  DistrustSettings settings;
  std::optional<TipEstimatorSettings> tipSettings;
  GroundTruth truth = GroundTruth::kAuto;
  bool video = true;
};

// Every recording's samples in one pool, its video's frames in one Table 3.
struct PooledEvaluation {
  EvaluationPool pool;
  EvaluateOverlay overlay;
};

// Evaluates the recordings on `jobs` threads, each recording apart, and pools them in the order
// given: the pool and the table are those of one recording after the other, bit for bit, and so
// are the messages on standard error, each recording's said when it is pooled. A progress bar
// with the time left is drawn on standard error meanwhile. Throws the InputError of the first
// recording, in that order, that cannot be evaluated.
PooledEvaluation EvaluateRecordings(const RecordingsToEvaluate& recordings, std::size_t jobs);

}  // namespace emtrust::cli
