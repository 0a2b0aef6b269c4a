#include "Pipeline/HandEyeCapture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust {
namespace {

constexpr int kMinStations = 3;             // two motions with distinct axes
constexpr std::size_t kHoldingSamples = 4;  // still over this many samples: "holding"

StillLimits MakeStillLimits(const HandEyeCaptureOptions& options) {
  StillLimits limits;
  limits.motion_mm = options.stillMotion_mm;
  limits.motion_deg = options.stillMotion_deg;
  limits.opticalNoise = options.solve.opticalNoise;
  limits.emNoise = options.solve.emNoise;
  return limits;
}

double MinAxisSpread_deg(const HandEyeCaptureOptions& options) {
  return MakeHandEyeOptions(options.solve).closedForm.minAxisSpread_deg;
}

}  // namespace

HandEyeCaptureOptions CaptureOptionsFor(const PlusConfiguration& configuration) {
  const EMTrustCalibration calibration = ReadCalibration(configuration);
  HandEyeCaptureOptions options;
  options.solve.rotationWeight_mmPerDeg = calibration.rotationWeight_mmPerDeg;
  options.solve.redundancyMethod = calibration.redundancyMethod;
  options.solve.maxPoseGap_s = calibration.maxPoseGap_s;
  options.opticalTimeOffset_s = configuration.DeviceTimeOffset_s(devices::kOptical).value_or(0.0);
  options.emTimeOffset_s = configuration.DeviceTimeOffset_s(devices::kEm).value_or(0.0);
  return options;
}

std::string Describe(const HandEyeCaptureResult& result) {
  const HandEyeResult& r = result.handEye;
  char text[160];
  std::snprintf(text, sizeof text,
                "%d stations (%d samples): residual RMS %.3f mm, %.3f°; distrust threshold %.3f",
                result.stations, r.stationsUsed, r.residualRms_mm, r.residualRms_deg,
                r.distrustThreshold);
  return text;
}

std::string Describe(const CapturedStation& station, int number) {
  char text[96];
  if (number == 1) {
    std::snprintf(text, sizeof text, "%d: %zu samples", number, station.samples.size());
  } else {
    std::snprintf(text, sizeof text, "%d: %zu samples, %.1f° from the nearest", number,
                  station.samples.size(), station.nearestAngle_deg);
  }
  return text;
}

HandEyeCapture::HandEyeCapture(const HandEyeCaptureOptions& options)
    : options_(options),
      shaftBodyToTracker_(512, options.opticalTimeOffset_s),
      emBodyToTracker_(512, options.opticalTimeOffset_s),
      hold_(options.hold_s, MakeStillLimits(options)) {}

void HandEyeCapture::OnTransform(const TransformMessage& message) {
  const std::string& name = message.deviceName;
  const bool shaftBody = name == names::kShaftBodyToTracker;
  const bool emBody = name == names::kEmBodyToTracker;
  if (!shaftBody && !emBody && name != names::kShaftToEmTracker) return;
  Rigid3 pose;
  RigidCheck check;
  const bool rigid = TryMakeRigid(message.transform.matrix(), RigidTolerance{}, &pose, &check) &&
                     std::isfinite(message.timestamp_s);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!rigid) {
    ++ignoredPoses_;
  } else if (shaftBody || emBody) {
    PoseTrack& track = shaftBody ? shaftBodyToTracker_ : emBodyToTracker_;
    if (!track.Add(message.timestamp_s, pose, TransformStatus::kOk)) ++ignoredPoses_;
  } else {
    OnShaftSample(message.timestamp_s + options_.emTimeOffset_s, pose);
  }
}

bool HandEyeCapture::LookUp(const PoseTrack& track, double time_s, Rigid3* pose) const {
  const AlignedPose aligned = track.At(time_s, options_.solve.maxPoseGap_s);
  if (aligned.ok()) *pose = aligned.pose;
  return aligned.ok();
}

void HandEyeCapture::OnShaftSample(double time_s, const Rigid3& shaftToEmTracker) {
  const bool first = hold_.size() == 0;
  if (!first && time_s <= hold_.newestTime_s()) {
    ++ignoredPoses_;
    return;
  }
  ++emSamples_;
  if (!first && time_s - hold_.newestTime_s() > options_.maxSampleGap_s) EndHold();
  HandEyeStation sample;
  sample.shaftToEmTracker = shaftToEmTracker;
  const bool seen = LookUp(shaftBodyToTracker_, time_s, &sample.shaftBodyToTracker);
  if (!seen || !LookUp(emBodyToTracker_, time_s, &sample.emBodyToTracker)) {
    EndHold();
    hint_ = seen ? Hint::kNoEmBody : Hint::kNoShaftBody;
    return;
  }
  const double runStart_s = hold_.size() == 0 ? time_s : hold_.runStart_s();
  hold_.Add(time_s, sample);
  if (hold_.runStart_s() != runStart_s) stationTakenThisHold_ = false;  // it moved: a new hold
  if (stationTakenThisHold_) return;  // the hint says what became of it until the user moves
  if (hold_.heldFor_s() >= options_.hold_s) {
    TakeStation();
    stationTakenThisHold_ = true;
  } else {
    hint_ = hold_.size() >= kHoldingSamples ? Hint::kHold : Hint::kMove;
  }
}

void HandEyeCapture::EndHold() {
  hold_.Clear();
  stationTakenThisHold_ = false;
}

void HandEyeCapture::TakeStation() {
  CapturedStation station;
  station.mean = hold_.Mean();
  station.time_s = hold_.newestTime_s();
  const Eigen::Matrix3d rotation = ShaftBodyToEmBody(station.mean).linear();
  double nearest_deg = std::numeric_limits<double>::infinity();
  int nearest = 0;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const Eigen::Matrix3d other = ShaftBodyToEmBody(stations_[i].mean).linear();
    const double angle_deg =
        DegFromRad(RotationAngle(Eigen::Matrix3d(other.transpose() * rotation)));
    if (angle_deg < nearest_deg) {
      nearest_deg = angle_deg;
      nearest = int(i) + 1;
    }
  }
  if (nearest_deg < options_.minStationAngle_deg) {
    ++rejectedHolds_;
    hint_ = Hint::kTooClose;
    tooCloseTo_ = nearest;
    tooCloseAngle_deg_ = nearest_deg;
    return;
  }
  station.nearestAngle_deg = stations_.empty() ? 0.0 : nearest_deg;
  station.samples = hold_.Samples();
  stations_.push_back(std::move(station));
  std::vector<HandEyeStation> means;
  means.reserve(stations_.size());
  for (const CapturedStation& s : stations_) means.push_back(s.mean);
  axisSpread_deg_ = StationAxisSpread_deg(means, MakeHandEyeOptions(options_.solve).closedForm);
  hint_ = Hint::kTaken;
}

std::string HandEyeCapture::HintText() const {
  const int count = int(stations_.size());
  const bool fewAxes = count >= 2 && axisSpread_deg_ < MinAxisSpread_deg(options_);
  const bool enough = count >= options_.targetStations && !fewAxes;
  char text[160];
  switch (hint_) {
    case Hint::kWaitingForEm:
      return "waiting for ShaftToEmTracker";
    case Hint::kNoShaftBody:
      return "ShaftBodyToTracker not seen: show the transducer's optical body to the tracker";
    case Hint::kNoEmBody:
      return "EmBodyToTracker not seen: show the transmitter's optical body to the tracker";
    case Hint::kTooClose:
      std::snprintf(text, sizeof text,
                    "within %.1f° of station %d: turn the transducer further (at least %.0f°)",
                    tooCloseAngle_deg_, tooCloseTo_, options_.minStationAngle_deg);
      return text;
    case Hint::kHold:
      if (enough) return "enough stations: solve";
      std::snprintf(text, sizeof text, "hold still (%.1f of %.1f s)", hold_.heldFor_s(),
                    options_.hold_s);
      return text;
    case Hint::kTaken:
      if (enough) return "enough stations: solve";
      return "station " + std::to_string(count) + " taken: " +
             (fewAxes ? "turn the transducer about another axis"
                      : "turn the transducer to a new orientation");
    case Hint::kMove:
      break;
  }
  if (enough) return "enough stations: solve";
  if (fewAxes) return "turn the transducer about another axis, then hold still";
  return "hold still in a new orientation";
}

HandEyeCaptureStatus HandEyeCapture::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  HandEyeCaptureStatus status;
  status.stations = int(stations_.size());
  status.targetStations = options_.targetStations;
  status.axisSpread_deg = axisSpread_deg_;
  status.minAxisSpread_deg = MinAxisSpread_deg(options_);
  status.progress = options_.targetStations > 0
                        ? std::min(1.0, double(stations_.size()) / double(options_.targetStations))
                        : 1.0;
  status.holding = hold_.size() >= kHoldingSamples;
  status.held_s = status.holding ? hold_.heldFor_s() : 0.0;
  status.hold_s = options_.hold_s;
  status.hint = HintText();
  status.emSamples = emSamples_;
  status.ignoredPoses = ignoredPoses_;
  status.rejectedHolds = rejectedHolds_;
  return status;
}

std::vector<CapturedStation> HandEyeCapture::stations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stations_;
}

HandEyeCaptureResult HandEyeCapture::Solve() const {
  std::vector<HandEyeStation> samples;
  int count = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    count = int(stations_.size());
    for (const CapturedStation& station : stations_) {
      samples.insert(samples.end(), station.samples.begin(), station.samples.end());
    }
  }
  if (count < kMinStations) {
    throw InputError("hand-eye capture", "stations",
                     "at least " + std::to_string(kMinStations) + " held in distinct orientations",
                     std::to_string(count));
  }
  HandEyeCaptureResult result;
  result.handEye = SolveHandEye(samples, options_.solve, "hand-eye capture");
  result.stations = count;
  return result;
}

void HandEyeCapture::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  EndHold();
  stations_.clear();
  axisSpread_deg_ = 0.0;
  rejectedHolds_ = 0;
  hint_ = emSamples_ == 0 ? Hint::kWaitingForEm : Hint::kMove;
}

}  // namespace emtrust
