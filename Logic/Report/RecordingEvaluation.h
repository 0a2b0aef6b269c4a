#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"
#include "Core/Tracking/Roc.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust {

// One evaluated EM sample of a recording, judged against its ground truth.
struct EvaluatedSample {
  std::string distortion;  // the frame's `Distortion` field, "all" without one
  bool distorted = false;  // the state at the calibrated threshold was DISTORTED
  double distrust = 0.0;
  double tipError_mm = 0.0;        // raw TipToTracker against the truth
  double tipRedundError_mm = 0.0;  // redundancy-corrected
};

// The samples of every recording given, pooled (`emtrust evaluate`): each frame that
// RecordingDetector evaluates — the code `emtrust detect` runs — with a tip and ground truth
// (the simulator's TipTrueToTracker) goes in; UNKNOWN samples are counted apart, as are
// samples without a tip or without truth.
class EvaluationPool {
 public:
  void Add(const FrameDetection& detection);
  const std::vector<EvaluatedSample>& samples() const { return samples_; }
  std::size_t unknown() const { return unknown_; }
  std::size_t withoutTruth() const { return withoutTruth_; }

 private:
  std::vector<EvaluatedSample> samples_;
  std::size_t unknown_ = 0;
  std::size_t withoutTruth_ = 0;
};

// Table 1 at `threshold`: a sample is flagged when its distrust exceeds the threshold, as the
// distrust monitor flags it (DISTORTED), so that at the calibrated threshold this is the states'
// table. (The ROC's operating points flag distrust ≥ a threshold; the two differ only for a
// sample exactly at it.)
DetectionTable DetectionAt(const std::vector<EvaluatedSample>& samples, double threshold,
                           double errorLimit_mm);

// Table 2: the ROC of the distrust for tip errors of at least each criterion.
std::vector<RocSummary> RocOf(const std::vector<EvaluatedSample>& samples,
                              const std::vector<double>& criteria_mm);

}  // namespace emtrust
