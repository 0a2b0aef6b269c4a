#include "Pipeline/RecordingDetector.h"

#include <limits>

#include "Pipeline/RecordedPose.h"

namespace emtrust {

RecordingDetector::RecordingDetector(const DistrustSettings& settings, std::string sourceName)
    : settings_(settings), sourceName_(std::move(sourceName)) {}

void RecordingDetector::SetTipEstimator(const TipEstimatorSettings& settings,
                                        std::function<const Rigid3*(std::size_t)> visionAt) {
  tipSettings_ = settings;
  visionAt_ = std::move(visionAt);
}

TransformStatus RecordingDetector::Pose(const SequenceFrame& frame, std::size_t index,
                                        const char* name, Rigid3* pose,
                                        const std::function<void(const std::string&)>& warn) {
  std::string problem;
  const TransformStatus status = RecordedPose(frame, index, name, sourceName_, pose, &problem);
  if (!problem.empty()) {
    ++nonRigidTransforms_;
    warn(problem + "; taken as INVALID");
  }
  return status;
}

void RecordingDetector::Run(const Sequence& recording,
                            const std::function<void(const FrameDetection&)>& onFrame,
                            const std::function<void(const std::string&)>& warn,
                            const std::function<void(std::size_t)>& progress) {
  DistrustMonitor monitor(settings_);
  std::optional<TipEstimator> tipEstimator;
  if (tipSettings_) tipEstimator.emplace(*tipSettings_);
  double previousTime_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const SequenceFrame& frame = recording.frame(i);
    const double time_s = frame.timestamp_s;
    if (time_s <= previousTime_s) {
      // The history only moves forward: a frame stamped at or before its predecessor is
      // reported and skipped rather than evaluated against poses from its future.
      ++outOfOrderFrames_;
      warn(sourceName_ + ": frame " + std::to_string(i) + ": Timestamp: expected a time after " +
           "the previous frame's " + std::to_string(previousTime_s) + " s, got " +
           std::to_string(time_s) + " s; frame skipped");
      continue;
    }
    previousTime_s = time_s;
    Rigid3 pose;
    TransformStatus status = Pose(frame, i, names::kShaftBodyToTracker, &pose, warn);
    if (status != TransformStatus::kMissing) monitor.AddShaftBodyToTracker(time_s, pose, status);
    status = Pose(frame, i, names::kEmBodyToTracker, &pose, warn);
    if (status != TransformStatus::kMissing) monitor.AddEmBodyToTracker(time_s, pose, status);

    Rigid3 shaft;
    const TransformStatus shaftStatus = Pose(frame, i, names::kShaftToEmTracker, &shaft, warn);
    if (FindTransform(frame, names::kShaftToEmTracker) == nullptr) continue;
    Rigid3 tip;
    const TransformStatus tipStatus = Pose(frame, i, names::kTipToEmTracker, &tip, warn);

    FrameDetection detection;
    detection.frameIndex = i;
    detection.frame = &frame;
    monitor.Evaluate(time_s, shaft, shaftStatus, &tip, tipStatus, &detection.sample);
    if (tipEstimator) tipEstimator->Update(&detection.sample, visionAt_ ? visionAt_(i) : nullptr);
    Rigid3 truth;
    const SequenceTransform* truthTransform = FindTransform(frame, names::kTipTrueToTracker);
    if (truthTransform != nullptr && IsValid(truthTransform->status) &&
        TryMakeRigid(truthTransform->matrix, RigidTolerance(), &truth, nullptr)) {
      detection.tipTrueToTracker = &truth;
    }
    onFrame(detection);
    if (progress) progress(i + 1);
  }
}

}  // namespace emtrust
