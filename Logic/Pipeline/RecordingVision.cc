#include "Pipeline/RecordingVision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Core/Tracking/PoseTrack.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/RecordedPose.h"
#include "Pipeline/RecordingDetector.h"
#include "Vision/TelescopeRotation.h"

namespace emtrust {
namespace {

constexpr const char* kLapBodyToTracker = "LapBodyToTracker";
constexpr const char* kTelescopeToTracker = "TelescopeToTracker";

struct EmSampleTime {
  double time_s;
  std::size_t frameIndex;
};

// The tracking recording as the frames need it: the four poses as tracks over the whole
// recording, and the EM samples RecordingDetector evaluates (frames with ShaftToEmTracker whose
// timestamp is after the previous frame's; the others it skips), in time order.
struct TrackingTracks {
  explicit TrackingTracks(const Sequence& tracking);

  PoseTrack emBody, tip, lapBody, telescope;
  std::vector<EmSampleTime> samples;
};

void AddRecorded(PoseTrack* track, const SequenceFrame& frame, std::size_t index,
                 const char* name) {
  Rigid3 pose;
  std::string problem;
  const TransformStatus status = RecordedPose(frame, index, name, "", &pose, &problem);
  if (status != TransformStatus::kMissing) track->Add(frame.timestamp_s, pose, status);
}

TrackingTracks::TrackingTracks(const Sequence& tracking)
    : emBody(tracking.frameCount()),
      tip(tracking.frameCount()),
      lapBody(tracking.frameCount()),
      telescope(tracking.frameCount()) {
  double previous_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tracking.frameCount(); ++i) {
    const SequenceFrame& frame = tracking.frame(i);
    if (!(frame.timestamp_s > previous_s)) continue;
    previous_s = frame.timestamp_s;
    AddRecorded(&emBody, frame, i, names::kEmBodyToTracker);
    AddRecorded(&tip, frame, i, names::kTipToEmTracker);
    AddRecorded(&lapBody, frame, i, kLapBodyToTracker);
    AddRecorded(&telescope, frame, i, kTelescopeToTracker);
    if (FindTransform(frame, names::kShaftToEmTracker) != nullptr) {
      samples.push_back({frame.timestamp_s, i});
    }
  }
}

// The evaluated EM sample nearest to `time_s`: its index in `samples`, or samples.size().
std::size_t Nearest(const std::vector<EmSampleTime>& samples, double time_s) {
  const auto after =
      std::lower_bound(samples.begin(), samples.end(), time_s,
                       [](const EmSampleTime& sample, double t) { return sample.time_s < t; });
  std::size_t best = samples.size();
  double bestGap_s = std::numeric_limits<double>::infinity();
  for (auto it : {after, after == samples.begin() ? samples.end() : after - 1}) {
    if (it == samples.end()) continue;
    const double gap_s = std::abs(it->time_s - time_s);
    if (gap_s < bestGap_s) {
      bestGap_s = gap_s;
      best = std::size_t(it - samples.begin());
    }
  }
  return best;
}

// The pose `name` of the video frame when it holds it, else looked up in the tracking
// recording; false with why in `reason`.
bool FramePose(const SequenceFrame& frame, std::size_t index, const char* name,
               const PoseTrack& track, double maxGap_s, const std::string& source,
               const std::function<void(const std::string&)>& warn, Rigid3* pose,
               std::string* reason) {
  std::string problem;
  const TransformStatus status = RecordedPose(frame, index, name, source, pose, &problem);
  if (!problem.empty()) warn(problem + "; taken as INVALID");
  if (status != TransformStatus::kMissing) {
    if (IsValid(status)) return true;
    *reason = std::string(name) + " " + std::string(ToString(status)) + " in the video frame";
    return false;
  }
  const AlignedPose aligned = track.At(frame.timestamp_s, maxGap_s);
  *pose = aligned.pose;
  if (aligned.ok()) return true;
  *reason = std::string(name) + " " + ToString(aligned.status) + " in the tracking recording";
  return false;
}

bool TrackPose(const PoseTrack& track, const char* name, double time_s, double maxGap_s,
               Rigid3* pose, std::string* reason) {
  const AlignedPose aligned = track.At(time_s, maxGap_s);
  *pose = aligned.pose;
  if (aligned.ok()) return true;
  *reason = std::string(name) + " " + ToString(aligned.status) + " in the tracking recording";
  return false;
}

}  // namespace

std::optional<VisionCalibration> VisionCalibrationOf(const EMTrustCalibration& calibration,
                                                     std::string* missing) {
  std::vector<std::string> absent;
  if (!calibration.camera) absent.push_back("camera (EMTrustCamera)");
  if (!calibration.cameraToLapBody) {
    absent.push_back("laparoscope hand-eye (Transform From=\"Camera\" To=\"LapBody\")");
  }
  if (!calibration.tipAxisBase_mm || !calibration.tipAxisDirection) {
    absent.push_back("tip axis (EMTrust TipAxisBaseMm, TipAxisDirection)");
  }
  if (!calibration.emTrackerToEmBody) {
    absent.push_back("EM hand-eye Y (Transform From=\"EmTracker\" To=\"EmBody\")");
  }
  missing->clear();
  for (const std::string& part : absent) *missing += (missing->empty() ? "" : ", ") + part;
  if (!absent.empty()) return std::nullopt;
  return VisionCalibration{CameraModelOf(*calibration.camera),
                           *calibration.cameraToLapBody,
                           calibration.telescopeToLapBody,
                           *calibration.tipAxisBase_mm,
                           *calibration.tipAxisDirection,
                           *calibration.emTrackerToEmBody,
                           calibration.maxPoseGap_s};
}

RecordingVision::RecordingVision(const VisionCalibration& calibration, std::string videoSource)
    : calibration_(calibration), videoSource_(std::move(videoSource)) {}

void RecordingVision::RequireVideo(const SequenceStream& video, const std::string& source) {
  const ImageGeometry& geometry = video.geometry();
  if (!geometry.HasPixels()) {
    throw InputError(source, "DimSize",
                     "a tracked video recording (8-bit RGB frames, as PLUS records a "
                     "laparoscope)",
                     "a tracking-only recording without pixels (DimSize 0 0 " +
                         std::to_string(video.frameCount()) + ")");
  }
  if (geometry.components != 3 || geometry.elementType != ElementType::kUInt8) {
    throw InputError(source, "ElementType, ElementNumberOfChannels",
                     "8-bit RGB video frames (MET_UCHAR, 3 channels)",
                     std::to_string(geometry.components) + " channel(s) of " +
                         std::to_string(ElementSize(geometry.elementType)) + "-byte elements");
  }
}

void RecordingVision::Run(const Sequence& tracking, SequenceStream& video,
                          const std::function<void(const RecordedVisionFrame&)>& onFrame,
                          const std::function<void(const std::string&)>& warn,
                          const std::function<void(std::size_t)>& progress) {
  RequireVideo(video, videoSource_);
  const int width_px = int(video.geometry().width);
  const int height_px = int(video.geometry().height);
  CameraModel camera = calibration_.camera;
  if (width_px != camera.width_px() || height_px != camera.height_px()) {
    warn(videoSource_ + ": frames of " + std::to_string(width_px) + " x " +
         std::to_string(height_px) + " px, the camera is calibrated at " +
         std::to_string(camera.width_px()) + " x " + std::to_string(camera.height_px()) +
         ": taken as that camera resampled (focal length and principal point scaled)");
    camera = camera.Scaled(width_px, height_px);
  }
  VisionCorrector corrector(camera, calibration_.tipAxisBase_mm, calibration_.tipAxisDirection);
  const TrackingTracks tracks(tracking);
  const double maxGap_s = calibration_.maxPoseGap_s;

  for (std::size_t i = 0; i < video.frameCount(); ++i) {
    const SequenceFrame& frame = video.frame(i);
    const Rgb8View image(video.FramePixels(i), width_px, height_px);
    RecordedVisionFrame out;
    out.videoFrameIndex = i;
    out.time_s = frame.timestamp_s;
    out.image = &image;
    out.videoFrame = &frame;
    const std::size_t nearest = Nearest(tracks.samples, frame.timestamp_s);
    out.emGap_s = nearest == tracks.samples.size()
                      ? std::numeric_limits<double>::infinity()
                      : std::abs(tracks.samples[nearest].time_s - frame.timestamp_s);
    if (out.emGap_s <= maxGap_s) out.emFrameIndex = tracks.samples[nearest].frameIndex;

    Rigid3 lapBody, emBody, tip;
    out.posesKnown = FramePose(frame, i, kLapBodyToTracker, tracks.lapBody, maxGap_s, videoSource_,
                               warn, &lapBody, &out.reason) &&
                     TrackPose(tracks.emBody, names::kEmBodyToTracker, frame.timestamp_s, maxGap_s,
                               &emBody, &out.reason) &&
                     TrackPose(tracks.tip, names::kTipToEmTracker, frame.timestamp_s, maxGap_s,
                               &tip, &out.reason);
    if (out.posesKnown) {
      Rigid3 cameraToLapBody = calibration_.cameraToLapBody;
      Rigid3 telescope;
      std::string noTelescope;
      // As online: without the telescope's pose the camera is taken at its calibrated angle.
      if (calibration_.telescopeToLapBody &&
          FramePose(frame, i, kTelescopeToTracker, tracks.telescope, maxGap_s, videoSource_, warn,
                    &telescope, &noTelescope)) {
        cameraToLapBody = CameraToLapBodyAt({cameraToLapBody, *calibration_.telescopeToLapBody},
                                            lapBody.inverse() * telescope);
      }
      out.cameraToTracker = lapBody * cameraToLapBody;
      out.tipToTracker = emBody * calibration_.emTrackerToEmBody * tip;
      out.searchedTipToTracker = out.tipToTracker;
      out.searchMargin_mm = corrector.options().roiMargin_mm;
      bool search = true;
      if (!searches_.empty() && out.emFrameIndex) {
        const TipSearch& chosen = searches_.at(*out.emFrameIndex);
        search = chosen.search;
        out.searchedTipToTracker = chosen.tipFromRaw * out.tipToTracker;
        out.searchMargin_mm = chosen.margin_mm;
      }
      if (frame.imageStatus == ImageStatus::kInvalid) {
        out.reason = "image INVALID";
      } else if (!search) {
        out.reason = "the tip's position too uncertain to search for";
      } else {
        out.correction = &corrector.Correct(image, out.cameraToTracker, out.searchedTipToTracker,
                                            out.searchMargin_mm);
        out.reason = Describe(out.correction->status);
      }
    }
    onFrame(out);
    if (progress) progress(i + 1);
  }
}

}  // namespace emtrust
