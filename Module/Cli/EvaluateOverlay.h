#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/PoseTrack.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/Sequence.h"
#include "Pipeline/RecordingVision.h"
#include "ProgressBar.h"
#include "Report/OverlayEvaluation.h"

namespace emtrust::cli {

// The paper's Table 3 for `emtrust evaluate`: each recording's laparoscope video
// (REC_Laparoscope.igs.mha beside it) goes through the vision-based correction as `emtrust
// detect` runs it (RecordingVision), and each frame with its tip body tracked goes into one
// OverlayEvaluation with the raw tip at the frame's time, the redundancy correction of the
// nearest EM sample applied to it, and the vision correction where there is one. The videos are
// read frame by frame (SequenceStream); one cut short or damaged part way gives the frames
// before, and videoError() says where it stopped. Recordings may be evaluated apart, each into
// an EvaluateOverlay of its own, and appended in order (Append).
class EvaluateOverlay {
 public:
  // Table 3 needs the vision calibration (camera, CameraToLapBody, tip axis) and TipToTipBody;
  // without them it is left out, and absentReason() says why.
  explicit EvaluateOverlay(const EMTrustCalibration& calibration);

  // A correction of each of the recording's frames, in Tracker coordinates (e.g.
  // TipRedundToTracker · TipToTracker⁻¹ of its EM sample), where the detector gave one.
  using Corrections = std::vector<std::optional<Rigid3>>;
  struct FrameCorrections {
    explicit FrameCorrections(std::size_t frames)
        : redundancy(frames), model(frames), fused(frames) {}
    Corrections redundancy;
    Corrections model;  // with a bending calibration
    Corrections fused;
  };
  // `searches`: where each EM sample's video frame looks for the tip (RecordingTipSearches;
  // empty: around the raw tips), as for VisionTips.
  // Warnings go to `report.warn`, each video frame done to its advance (VideoFrames says how
  // many there are to do).
  void Add(const std::string& recordingPath, const Sequence& recording,
           const FrameCorrections& corrections, const std::vector<TipSearch>& searches,
           const JobReport& report);
  // The vision-corrected tip of each of the recording's frames (that of the video frame nearest
  // its EM sample, where the correction was applied), for the fused tip as `detect` has it: a
  // pass of its own over the video before the detector runs; empty where Table 3 is left out.
  std::vector<std::optional<Rigid3>> VisionTips(const std::string& recordingPath,
                                                const Sequence& recording,
                                                const std::vector<TipSearch>& searches,
                                                const JobReport& report);
  // Whether Add or VisionTips will find a video beside `recordingPath` to use.
  bool HasVideo(const std::string& recordingPath) const;
  // Its frames (its header read), 0 without one: the work of each of its passes.
  std::size_t VideoFrames(const std::string& recordingPath) const;

  // The frames of `later` (a recording evaluated apart) after this one's, as if Add had run on
  // them here; a video of another frame size than the first one's is left out, said to `warn`.
  void Append(EvaluateOverlay&& later, const std::function<void(const std::string&)>& warn);

  // The first video's InputError, naming the frame, when it could not be read to its end.
  const std::string& videoError() const { return videoError_; }

  bool ran() const { return evaluation_ != nullptr; }
  const std::string& absentReason() const { return reason_; }
  // {"Undistorted": {...}, "Distorted": {...}} (OverlayErrorTable) and the frames' counts.
  nlohmann::json TableJson() const;
  nlohmann::json FramesJson() const;
  void WriteCsv(const std::string& path) const;

 private:
  void AddFrame(const RecordedVisionFrame& frame, const Sequence& recording,
                const FrameCorrections& corrections, const PoseTrack& tipBodies);
  // TipBodyToTracker at the frame: its own, else interpolated in the tracking recording.
  bool TipBodyAt(const RecordedVisionFrame& frame, const PoseTrack& tipBodies,
                 Rigid3* tipBodyToTracker) const;

  std::optional<VisionCalibration> vision_;
  Rigid3 tipToTipBody_ = Rigid3::Identity();
  std::string reason_;
  std::unique_ptr<OverlayEvaluation> evaluation_;  // made for the first video's frame size
  std::string firstVideo_;                         // its path
  int width_px_ = 0;
  int height_px_ = 0;
  std::string videoError_;
  long videoFrames_ = 0;
  long withoutPoses_ = 0;  // camera, tip, EM sample or tip body not known at the frame
};

}  // namespace emtrust::cli
