#pragma once

#include <memory>
#include <string>

#include "DetectVision.h"
#include "IO/Sequence/Sequence.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust::cli {

// Where `emtrust detect` puts its per-frame results.
class DetectionOutput {
 public:
  virtual ~DetectionOutput() = default;
  // `vision`: the vision-based correction of the video frame nearest to the sample, or null.
  virtual void Add(const FrameDetection& detection, const VisionCell* vision) = 0;
  virtual void Close() = 0;  // throws InputError naming the file when it cannot be written
};

// A CSV table for "*.csv", otherwise a copy of `recording` with the results as per-frame fields
// (Distrust, DistrustTranslation_mm, DistrustRotation_deg, State, Reason, and VisionReason where
// a video frame is the sample's) and transforms (ShaftToTracker, TipToTracker,
// TipRedundToTracker, TipVisionToTracker: INVALID where not corrected; with a bending model
// `withModel`, TipDistrust_mm, TipFusedSigma_mm, TipModelToTracker and TipFusedToTracker too:
// the fused tip's INVALID and its numbers nan where no estimate fits the model), written in the
// format the name says. The CSV has every column always, empty where not known.
std::unique_ptr<DetectionOutput> OpenDetectionOutput(const std::string& path,
                                                     const Sequence& recording, bool withModel);

}  // namespace emtrust::cli
