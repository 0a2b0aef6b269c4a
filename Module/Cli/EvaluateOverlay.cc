#include "EvaluateOverlay.h"

#include <filesystem>
#include <limits>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceFormat.h"
#include "IO/Sequence/SequenceStream.h"
#include "Pipeline/RecordedPose.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust::cli {
namespace {

bool Distorted(const SequenceFrame& video, const SequenceFrame& tracking) {
  for (const SequenceFrame* frame : {&video, &tracking}) {
    if (const std::string* value = FindField(frame->fields, "Distortion")) {
      return *value != "none";
    }
  }
  return false;
}

}  // namespace

EvaluateOverlay::EvaluateOverlay(const EMTrustCalibration& calibration) {
  std::string missing;
  vision_ = VisionCalibrationOf(calibration, &missing);
  if (!calibration.tipToTipBody) {
    missing +=
        std::string(missing.empty() ? "" : ", ") + "TipToTipBody (emtrust calibrate tipbody)";
  }
  if (!missing.empty()) {
    vision_.reset();
    reason_ = "the calibration has no " + missing;
    return;
  }
  tipToTipBody_ = *calibration.tipToTipBody;
  reason_ = "no recording has a laparoscope video beside it (REC_Laparoscope.igs.mha)";
}

bool EvaluateOverlay::HasVideo(const std::string& recordingPath) const {
  return vision_ && std::filesystem::is_regular_file(CompanionPath(recordingPath, "Laparoscope"));
}

std::size_t EvaluateOverlay::VideoFrames(const std::string& recordingPath) const {
  return HasVideo(recordingPath)
             ? SequenceStream(CompanionPath(recordingPath, "Laparoscope")).frameCount()
             : 0;
}

void EvaluateOverlay::Add(const std::string& recordingPath, const Sequence& recording,
                          const FrameCorrections& corrections,
                          const std::vector<TipSearch>& searches, const JobReport& report) {
  if (!HasVideo(recordingPath)) return;
  const std::string videoPath = CompanionPath(recordingPath, "Laparoscope");
  SequenceStream video(videoPath);
  report.warn(videoPath + ": " + std::to_string(video.frameCount()) + " frames");
  RecordingVision::RequireVideo(video, videoPath);
  const int width_px = int(video.geometry().width);
  const int height_px = int(video.geometry().height);
  if (evaluation_ == nullptr) {
    width_px_ = width_px;
    height_px_ = height_px;
    firstVideo_ = videoPath;
    const CameraModel& camera = vision_->camera;
    evaluation_ = std::make_unique<OverlayEvaluation>(
        camera.width_px() == width_px_ && camera.height_px() == height_px_
            ? camera
            : camera.Scaled(width_px_, height_px_),
        tipToTipBody_);
  } else if (width_px != width_px_ || height_px != height_px_) {
    report.warn(videoPath + ": frames of " + std::to_string(width_px) + " x " +
                std::to_string(height_px) + ", not the first video's " + std::to_string(width_px_) +
                " x " + std::to_string(height_px_) + "; left out of Table 3");
    return;
  }
  PoseTrack tipBodies(recording.frameCount() + 1);
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    Rigid3 pose;
    std::string problem;
    const SequenceFrame& frame = recording.frame(i);
    const TransformStatus status =
        RecordedPose(frame, i, names::kTipBodyToTracker, recordingPath, &pose, &problem);
    if (status != TransformStatus::kMissing) tipBodies.Add(frame.timestamp_s, pose, status);
  }
  int warnings = 0;
  std::size_t done = 0;
  RecordingVision pass(*vision_, videoPath);
  pass.SetTipSearches(searches);
  try {
    pass.Run(
        recording, video,
        [&](const RecordedVisionFrame& frame) {
          AddFrame(frame, recording, corrections, tipBodies);
        },
        [&](const std::string& message) {
          if (++warnings <= 5) report.warn(message);
        },
        [&](std::size_t now) {
          report.advance(double(now - done));
          done = now;
        });
  } catch (const InputError& error) {
    if (videoError_.empty()) videoError_ = error.what();
    report.warn(videoPath + ": Table 3 stopped after its first " + std::to_string(done) +
                " frames, which it holds: " + error.what());
  }
}

std::vector<std::optional<Rigid3>> EvaluateOverlay::VisionTips(
    const std::string& recordingPath, const Sequence& recording,
    const std::vector<TipSearch>& searches, const JobReport& report) {
  std::vector<std::optional<Rigid3>> tips(recording.frameCount());
  if (!HasVideo(recordingPath)) return tips;
  const std::string videoPath = CompanionPath(recordingPath, "Laparoscope");
  SequenceStream video(videoPath);
  RecordingVision::RequireVideo(video, videoPath);
  std::vector<double> gaps_s(recording.frameCount(), std::numeric_limits<double>::infinity());
  std::size_t done = 0;
  RecordingVision pass(*vision_, videoPath);
  pass.SetTipSearches(searches);
  try {
    pass.Run(
        recording, video,
        [&](const RecordedVisionFrame& frame) {
          if (!frame.emFrameIndex || frame.emGap_s >= gaps_s[*frame.emFrameIndex]) return;
          gaps_s[*frame.emFrameIndex] = frame.emGap_s;  // the nearest frame has the sample
          const bool corrected = frame.correction != nullptr && frame.correction->corrected();
          tips[*frame.emFrameIndex] =
              corrected ? std::optional<Rigid3>(frame.correction->tipVisionToTracker)
                        : std::nullopt;
        },
        [](const std::string&) {},  // the pass for Table 3 warns
        [&](std::size_t now) {
          report.advance(double(now - done));
          done = now;
        });
  } catch (const InputError& error) {
    // The pass for Table 3 stops at the same frame and says so; the tips found before are kept.
    if (videoError_.empty()) videoError_ = error.what();
  }
  return tips;
}

void EvaluateOverlay::Append(EvaluateOverlay&& later,
                             const std::function<void(const std::string&)>& warn) {
  if (videoError_.empty()) videoError_ = later.videoError_;
  if (later.evaluation_ == nullptr) return;
  if (evaluation_ == nullptr) {
    evaluation_ = std::move(later.evaluation_);
    firstVideo_ = later.firstVideo_;
    width_px_ = later.width_px_;
    height_px_ = later.height_px_;
  } else if (later.width_px_ != width_px_ || later.height_px_ != height_px_) {
    warn(later.firstVideo_ + ": frames of " + std::to_string(later.width_px_) + " x " +
         std::to_string(later.height_px_) + ", not the first video's " + std::to_string(width_px_) +
         " x " + std::to_string(height_px_) + "; left out of Table 3");
    return;
  } else {
    evaluation_->Append(*later.evaluation_);
  }
  videoFrames_ += later.videoFrames_;
  withoutPoses_ += later.withoutPoses_;
}

bool EvaluateOverlay::TipBodyAt(const RecordedVisionFrame& frame, const PoseTrack& tipBodies,
                                Rigid3* tipBodyToTracker) const {
  std::string problem;
  const TransformStatus own =
      RecordedPose(*frame.videoFrame, frame.videoFrameIndex, names::kTipBodyToTracker, "video",
                   tipBodyToTracker, &problem);
  if (own != TransformStatus::kMissing) return IsValid(own);
  const AlignedPose aligned = tipBodies.At(frame.time_s, vision_->maxPoseGap_s);
  *tipBodyToTracker = aligned.pose;
  return aligned.ok();
}

void EvaluateOverlay::AddFrame(const RecordedVisionFrame& frame, const Sequence& recording,
                               const FrameCorrections& corrections, const PoseTrack& tipBodies) {
  ++videoFrames_;
  OverlayFrameInput input;
  const bool known = frame.posesKnown && frame.image != nullptr && frame.emFrameIndex &&
                     corrections.redundancy.at(*frame.emFrameIndex) &&
                     TipBodyAt(frame, tipBodies, &input.tipBodyToTracker);
  if (!known) {
    ++withoutPoses_;
    return;
  }
  input.image = frame.image;
  input.cameraToTracker = frame.cameraToTracker;
  input.distorted = Distorted(*frame.videoFrame, recording.frame(*frame.emFrameIndex));
  input.tipToTracker = frame.tipToTracker;
  // The nearest EM sample's correction, applied to the tip at the frame's time.
  const std::size_t em = *frame.emFrameIndex;
  input.tipRedundToTracker = *corrections.redundancy[em] * frame.tipToTracker;
  Rigid3 model, fused;
  if (corrections.model[em]) {
    model = *corrections.model[em] * frame.tipToTracker;
    input.tipModelToTracker = &model;
  }
  if (corrections.fused[em]) {
    fused = *corrections.fused[em] * frame.tipToTracker;
    input.tipFusedToTracker = &fused;
  }
  if (frame.correction != nullptr && frame.correction->corrected()) {
    input.tipVisionToTracker = &frame.correction->tipVisionToTracker;
  }
  evaluation_->Add(input);
}

nlohmann::json EvaluateOverlay::TableJson() const { return evaluation_->table().ToJson(); }

nlohmann::json EvaluateOverlay::FramesJson() const {
  return {{"VideoFrames", videoFrames_},
          {"WithoutPoses", withoutPoses_},
          {"Segmented", evaluation_->segmented()},
          {"Projected", evaluation_->projected()},
          {"MarkerOutOfView", evaluation_->withMarkerStatus(MarkerStatus::kOutOfView)},
          {"MarkerPartial", evaluation_->withMarkerStatus(MarkerStatus::kPartial)},
          {"MarkerNotFound", evaluation_->withMarkerStatus(MarkerStatus::kNonePlausible)},
          {"OutsideFiveToTwentyCm", evaluation_->rejected()}};
}

void EvaluateOverlay::WriteCsv(const std::string& path) const {
  WriteOverlayCsv(evaluation_->table(), path);
}

}  // namespace emtrust::cli
