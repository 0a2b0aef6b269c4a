#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "Core/Tracking/PoseTrack.h"
#include "IGTL/Messages.h"
#include "Pipeline/HandEyeSolve.h"
#include "Pipeline/HoldWindow.h"

namespace emtrust {

struct HandEyeCaptureOptions {
  double hold_s = 0.5;  // how long the transducer must be still for a station
  // How far it may move meanwhile (the trackers' noise comes on top: StillLimits).
  double stillMotion_mm = 1.0;
  double stillMotion_deg = 0.5;
  double minStationAngle_deg = 10.0;  // a new station differs in rotation from every earlier one
  int targetStations = 12;            // progress 1 and "enough stations" from here
  double maxSampleGap_s = 0.25;       // a longer silence of the EM sensor ends the hold
  // PLUS LocalTimeOffsetSec of each tracker, as the calibration file has them (0 when unknown:
  // a held transducer does not move, so the offsets matter only at the ends of a hold).
  double opticalTimeOffset_s = 0.0;
  double emTimeOffset_s = 0.0;
  // The solve's settings; its trackers' noise also sets how still "still" is, and its
  // maxPoseGap_s how far from the EM sample the optical poses may be looked up.
  HandEyeSolveSettings solve;
};

// The options for the setup that `configuration` describes: the LocalTimeOffsetSec of the
// optical and EM tracker devices (OnlineSettings.h's device ids) and the settings stored with a
// hand-eye result (rotation weight, redundancy method, largest pose gap); defaults for what it
// lacks. Throws InputError for a calibration ReadCalibration refuses.
HandEyeCaptureOptions CaptureOptionsFor(const PlusConfiguration& configuration);

// One station: the poses of a hold averaged, and the samples they were averaged from.
struct CapturedStation {
  HandEyeStation mean;
  std::vector<HandEyeStation> samples;
  double time_s = 0.0;            // of the newest sample, on the EM tracker's (corrected) clock
  double nearestAngle_deg = 0.0;  // rotation from the nearest earlier station; 0 for the first
};

struct HandEyeCaptureStatus {
  int stations = 0;
  int targetStations = 0;
  double axisSpread_deg = 0.0;     // StationAxisSpread_deg of the stations' means
  double minAxisSpread_deg = 0.0;  // below it the solve refuses
  double progress = 0.0;           // stations / target, at most 1
  bool holding = false;            // still for long enough to tell
  double held_s = 0.0;
  double hold_s = 0.0;
  std::string hint;                 // one line for the user: what to do next
  std::uint64_t emSamples = 0;      // ShaftToEmTracker samples seen
  std::uint64_t ignoredPoses = 0;   // not rigid (NaN included) or out of time order
  std::uint64_t rejectedHolds = 0;  // too close in rotation to an earlier station
};

// The capture's solve: the hand-eye result over every sample of every station, and how many
// stations those samples came from.
struct HandEyeCaptureResult {
  HandEyeResult handEye;
  int stations = 0;
};

// For the panel: "24 stations (488 samples): residual RMS 1.614 mm, 0.513°; distrust threshold
// 6.069", and "3: 20 samples, 37.7° from the nearest" for station number 3.
std::string Describe(const HandEyeCaptureResult& result);
std::string Describe(const CapturedStation& station, int number);

// Guided capture of hand-eye stations from the live streams (issue 11's calibration panel): the
// user holds the transducer still in one orientation after another, and every hold of `hold_s`
// becomes a station, from the poses looked up at the EM sample times (the optical ones
// interpolated, as the online pipeline does) averaged over the hold. A hold whose rotation is
// within `minStationAngle_deg` of an earlier station's adds nothing, and the status says so.
//
// Solve() runs `emtrust calibrate handeye`'s solve (SolveHandEye) on every sample of every
// station, as the command takes every held frame of a recording: the averaged stations pick the
// orientations, but the residuals and the distrust threshold must be those of single samples,
// which is what the online detector sees (averages would put the threshold √n too low).
//
// Thread-safe: OnTransform runs on the session's tracking thread, the rest on the host's; no
// call waits for more than a copy of the status or the stations. OnTransform allocates nothing
// once warm, except when it takes a station.
class HandEyeCapture {
 public:
  explicit HandEyeCapture(const HandEyeCaptureOptions& options = {});

  // ShaftBodyToTracker and EmBodyToTracker are kept, ShaftToEmTracker samples judged (timestamps
  // on the sender's clocks, the options' offsets added); other names are ignored, and so are
  // poses that are not rigid, counted.
  void OnTransform(const TransformMessage& message);

  HandEyeCaptureStatus status() const;
  std::vector<CapturedStation> stations() const;
  const HandEyeCaptureOptions& options() const { return options_; }

  // The solve over the stations so far. Throws InputError with the reason ("hand-eye capture:
  // ..."): fewer than 3 stations, rotation axes too close to parallel, ...
  HandEyeCaptureResult Solve() const;

  void Clear();  // forgets the stations and the hold

 private:
  enum class Hint { kWaitingForEm, kNoShaftBody, kNoEmBody, kMove, kHold, kTaken, kTooClose };

  void OnShaftSample(double time_s, const Rigid3& shaftToEmTracker);
  bool LookUp(const PoseTrack& track, double time_s, Rigid3* pose) const;
  void EndHold();  // a gap in the samples: what follows is a new hold
  void TakeStation();
  std::string HintText() const;

  const HandEyeCaptureOptions options_;
  mutable std::mutex mutex_;
  PoseTrack shaftBodyToTracker_;
  PoseTrack emBodyToTracker_;
  HoldWindow hold_;
  bool stationTakenThisHold_ = false;
  std::vector<CapturedStation> stations_;
  double axisSpread_deg_ = 0.0;
  Hint hint_ = Hint::kWaitingForEm;
  int tooCloseTo_ = 0;  // 1-based station the last rejected hold was near
  double tooCloseAngle_deg_ = 0.0;
  std::uint64_t emSamples_ = 0;
  std::uint64_t ignoredPoses_ = 0;
  std::uint64_t rejectedHolds_ = 0;
};

}  // namespace emtrust
