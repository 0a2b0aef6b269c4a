#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// PLUS names of the transforms EMTrust reads from a recording (ARCHITECTURE §1).
namespace names {
inline constexpr const char* kShaftBodyToTracker = "ShaftBodyToTracker";
inline constexpr const char* kEmBodyToTracker = "EmBodyToTracker";
inline constexpr const char* kShaftToEmTracker = "ShaftToEmTracker";
inline constexpr const char* kTipToEmTracker = "TipToEmTracker";
inline constexpr const char* kTipTrueToTracker = "TipTrueToTracker";  // simulator ground truth
inline constexpr const char* kTipBodyToTracker = "TipBodyToTracker";  // the evaluation's tip body
}  // namespace names

// The distrust result for one recorded frame with a shaft-sensor sample.
struct FrameDetection {
  std::size_t frameIndex = 0;
  SampleResult sample;
  const SequenceFrame* frame = nullptr;      // the recorded frame
  const Rigid3* tipTrueToTracker = nullptr;  // ground truth when the recording has it
};

// Offline error detection over a PLUS recording: each frame's optical poses go into the
// distrust monitor, then each frame's shaft-sensor sample is evaluated, exactly as the online
// logic does it with live streams. A transform that is not rigid is treated as INVALID, and a
// frame whose timestamp is not after its predecessor's is skipped; both are reported through
// `warn` (file, frame, field and what was wrong).
class RecordingDetector {
 public:
  RecordingDetector(const DistrustSettings& settings, std::string sourceName);

  // With a bending model, each sample also goes through the tip estimator; `visionAt` gives the
  // vision-corrected tip of a frame (by index) where a video frame corrected it, or null.
  void SetTipEstimator(const TipEstimatorSettings& settings,
                       std::function<const Rigid3*(std::size_t)> visionAt = {});

  void Run(const Sequence& recording, const std::function<void(const FrameDetection&)>& onFrame,
           const std::function<void(const std::string&)>& warn,
           const std::function<void(std::size_t)>& progress = {});

  std::size_t nonRigidTransforms() const { return nonRigidTransforms_; }
  std::size_t outOfOrderFrames() const { return outOfOrderFrames_; }

 private:
  // The frame's transform `name` as a rigid pose, with its status (kMissing when absent,
  // kInvalid when not rigid).
  TransformStatus Pose(const SequenceFrame& frame, std::size_t index, const char* name,
                       Rigid3* pose, const std::function<void(const std::string&)>& warn);

  DistrustSettings settings_;
  std::optional<TipEstimatorSettings> tipSettings_;
  std::function<const Rigid3*(std::size_t)> visionAt_;
  std::string sourceName_;
  std::size_t nonRigidTransforms_ = 0;
  std::size_t outOfOrderFrames_ = 0;
};

}  // namespace emtrust
