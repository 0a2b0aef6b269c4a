#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceStream.h"
#include "Pipeline/TipSearch.h"
#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"
#include "Vision/VisionCorrection.h"

namespace emtrust {

// What the vision-based correction needs of a calibration.
struct VisionCalibration {
  CameraModel camera;
  Rigid3 cameraToLapBody = Rigid3::Identity();  // at the telescope's reference angle
  std::optional<Rigid3> telescopeToLapBody;     // that angle; without it the camera is fixed
  Eigen::Vector3d tipAxisBase_mm = Eigen::Vector3d::Zero();  // b, Tip coordinates
  Eigen::Vector3d tipAxisDirection = Eigen::Vector3d::UnitZ();
  Rigid3 emTrackerToEmBody = Rigid3::Identity();  // hand-eye Y, for the raw tip chain
  double maxPoseGap_s = 0.1;
};

// The parts of `calibration` the correction needs, or nothing with `*missing` naming each
// absent one ("camera (EMTrustCamera)", ...), joined by ", ".
std::optional<VisionCalibration> VisionCalibrationOf(const EMTrustCalibration& calibration,
                                                     std::string* missing);

// One laparoscope frame of a tracked video recording, as the correction saw it.
struct RecordedVisionFrame {
  std::size_t videoFrameIndex = 0;
  double time_s = 0.0;  // the frame's timestamp
  // The tracking recording's frame holding the EM sample nearest in time among those that
  // RecordingDetector evaluates, when one lies within maxPoseGap_s; emGap_s is its distance
  // (or the nearest one's, beyond the gap; infinite without any).
  std::optional<std::size_t> emFrameIndex;
  double emGap_s = 0.0;
  // Both poses were found; the correction ran when `correction` is set too (the image valid).
  bool posesKnown = false;
  Rigid3 cameraToTracker = Rigid3::Identity();  // LapBodyToTracker · CameraToLapBody(telescope)
  Rigid3 tipToTracker = Rigid3::Identity();     // EmBodyToTracker · Y · TipToEmTracker, raw
  // Where the correction looked: the raw tip, or the fused one (SetTipSearches), and how far.
  Rigid3 searchedTipToTracker = Rigid3::Identity();
  double searchMargin_mm = 0.0;
  const VisionCorrectionResult* correction = nullptr;
  // "corrected", the correction's Describe(status), or why it could not run.
  std::string reason;
  const Rgb8View* image = nullptr;            // the frame's pixels, in the stream's buffer
  const SequenceFrame* videoFrame = nullptr;  // its fields (truth, Distortion) for callers
};

// The vision-based correction (VisionCorrector) over the frames of a tracked video recording
// (PLUS: RGB frames, each with the trackers' poses at its timestamp) beside a tracking
// recording, offline and on the recordings' own time base, as RecordingDetector takes them.
// Per frame at its timestamp: LapBodyToTracker and TelescopeToTracker from the frame's own
// transforms when it has them, else interpolated in the tracking recording; the raw tip
// EmBodyToTracker · EmTrackerToEmBody · TipToEmTracker interpolated in the tracking recording
// (PoseTrack: SLERP, never beyond maxPoseGap_s). The video is read frame by frame (SequenceStream),
// its pixels used in place in the stream's buffer; a frame whose pixels cannot be read ends the
// pass with the stream's InputError, after the frames before it.
// A video whose frames are not of the calibrated camera's size is taken as that camera
// resampled (CameraModel::Scaled, as the overlay takes it), said once through `warn`.
class RecordingVision {
 public:
  RecordingVision(const VisionCalibration& calibration, std::string videoSource);

  // Throws InputError naming `source` unless `video` holds 8-bit RGB frames.
  static void RequireVideo(const SequenceStream& video, const std::string& source);

  // Where to look for the tip of each tracking frame's EM sample (RecordingTipSearches): the
  // video frame nearest to it searches around its fused tip, carried to the frame's time. Without
  // them, every frame searches around the raw tip with the corrector's own margin.
  void SetTipSearches(std::vector<TipSearch> searches) { searches_ = std::move(searches); }

  // Calls `onFrame` for every video frame in order. Problems with a frame's own transforms go
  // to `warn`; the tracking recording's are RecordingDetector's to report.
  void Run(const Sequence& tracking, SequenceStream& video,
           const std::function<void(const RecordedVisionFrame&)>& onFrame,
           const std::function<void(const std::string&)>& warn,
           const std::function<void(std::size_t)>& progress = {});

 private:
  VisionCalibration calibration_;
  std::string videoSource_;
  std::vector<TipSearch> searches_;
};

}  // namespace emtrust
