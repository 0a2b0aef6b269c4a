#include "EvaluateRecordings.h"

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceStream.h"
#include "OrderedJobs.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/TipSearch.h"
#include "ProgressBar.h"
#include "RecordingInput.h"
#include "Vision/VisionCorrection.h"

namespace emtrust::cli {
namespace {

// Progress units: a video frame's vision pass; a tracking frame through the detector costs
// about a fiftieth of one (`emtrust evaluate` on the paper protocol).
constexpr double kTrackingFrameUnits = 0.02;
constexpr int kWarningsShown = 5;

// One recording's share of the evaluation, made apart from the others.
struct RecordingShare {
  EvaluationPool pool;
  EvaluateOverlay overlay;
  std::vector<std::string> messages;  // its warnings, said when it is pooled
};

// Refuses a recording with no ground truth `truth` may use, naming what it holds.
void RequireGroundTruth(const Sequence& recording, const std::string& path, GroundTruth truth,
                        bool haveTipToTipBody) {
  const bool tipBody = haveTipToTipBody && Holds(recording, names::kTipBodyToTracker);
  const bool simulator = Holds(recording, names::kTipTrueToTracker);
  if ((truth != GroundTruth::kSimulator && tipBody) ||
      (truth != GroundTruth::kTipBody && simulator)) {
    return;
  }
  std::string wanted = truth == GroundTruth::kSimulator
                           ? "TipTrueToTracker (a simulated recording)"
                           : "TipBodyToTracker with TipToTipBody in the calibration (emtrust "
                             "calibrate tipbody)";
  if (truth == GroundTruth::kAuto) wanted += ", or TipTrueToTracker (a simulated recording)";
  std::string held;
  for (const std::string& name : recording.TransformNames()) {
    held += (held.empty() ? "" : ", ") + name;
  }
  if (!haveTipToTipBody && Holds(recording, names::kTipBodyToTracker)) {
    held += "; the calibration has no TipToTipBody";
  }
  throw InputError(path, "ground truth", wanted, held.empty() ? "no transforms" : "only " + held);
}

// The recording through the detector into a pool of its own, and its video into Table 3.
RecordingShare EvaluateOne(const RecordingsToEvaluate& what, std::size_t index, ProgressBar& bar) {
  const std::string& path = what.paths[index];
  const EMTrustCalibration& calibration = *what.calibration;
  RecordingShare share{
      EvaluationPool(what.truth, calibration.tipToTipBody), EvaluateOverlay(calibration), {}};
  const JobReport report{
      [&share](const std::string& message) { share.messages.push_back(message); },
      [&bar, index](double units) { bar.Expect(index, units); },
      [&bar, index](double units) { bar.Advance(index, units); }};
  const Sequence recording = SequenceStream(path).TakeWithoutPixels();
  report.warn(path + ": " + std::to_string(recording.frameCount()) + " frames");
  RequireTransforms(recording, path, {names::kShaftToEmTracker, names::kTipToEmTracker});
  RequireGroundTruth(recording, path, what.truth, calibration.tipToTipBody.has_value());
  const DistrustSettings& settings = what.settings;
  // With a bending calibration the video is searched around each sample's fused tip, from a
  // pass without it; the vision tips then join the fusion.
  const bool searchFirst = what.tipSettings && what.video && share.overlay.HasVideo(path);
  const double frames = double(recording.frameCount());
  // All of the recording's work at once, for the time left: the detector's passes over the
  // tracking, each pass over the video.
  const double videoFrames = what.video ? double(share.overlay.VideoFrames(path)) : 0.0;
  report.expect(frames * kTrackingFrameUnits * (searchFirst ? 2 : 1) +
                videoFrames * (searchFirst ? 2 : 1));
  std::vector<TipSearch> searches;
  std::vector<std::optional<Rigid3>> visionTips;
  if (searchFirst) {
    searches = RecordingTipSearches(recording, settings, *what.tipSettings,
                                    VisionCorrectionOptions().roiMargin_mm, path);
    report.advance(frames * kTrackingFrameUnits);
    visionTips = share.overlay.VisionTips(path, recording, searches, report);
  }
  RecordingDetector detector(settings, path);
  if (what.tipSettings) {
    detector.SetTipEstimator(*what.tipSettings, [&visionTips](std::size_t frame) -> const Rigid3* {
      return frame < visionTips.size() && visionTips[frame] ? &*visionTips[frame] : nullptr;
    });
  }
  share.pool.StartRecording(recording, settings);
  EvaluateOverlay::FrameCorrections corrections(recording.frameCount());
  int warnings = 0;
  std::size_t done = 0;
  detector.Run(
      recording,
      [&](const FrameDetection& detection) {
        share.pool.Add(detection);
        const SampleResult& sample = detection.sample;
        const Rigid3 rawInverse = sample.tipToTracker.inverse();
        if (sample.hasTip && sample.state != TrustState::kUnknown) {
          corrections.redundancy[detection.frameIndex] = sample.tipRedundToTracker * rawInverse;
        }
        if (sample.hasModel)
          corrections.model[detection.frameIndex] = sample.tipModelToTracker * rawInverse;
        if (sample.hasFused)
          corrections.fused[detection.frameIndex] = sample.tipFusedToTracker * rawInverse;
      },
      [&](const std::string& message) {
        if (++warnings <= kWarningsShown) report.warn(message);
      },
      [&](std::size_t now) {
        report.advance(double(now - done) * kTrackingFrameUnits);
        done = now;
      });
  if (what.video) share.overlay.Add(path, recording, corrections, searches, report);
  bar.Finish(index);
  return share;
}

}  // namespace

PooledEvaluation EvaluateRecordings(const RecordingsToEvaluate& what, std::size_t jobs) {
  PooledEvaluation pooled{EvaluationPool(what.truth, what.calibration->tipToTipBody),
                          EvaluateOverlay(*what.calibration)};
  ProgressBar bar("emtrust evaluate", what.paths.size());
  const auto say = [&bar](const std::string& message) { bar.Say("emtrust evaluate: " + message); };
  RunInOrder<RecordingShare>(
      what.paths.size(), jobs, [&](std::size_t index) { return EvaluateOne(what, index, bar); },
      [&](std::size_t, RecordingShare&& share) {
        for (const std::string& message : share.messages) say(message);
        pooled.pool.Append(std::move(share.pool));
        pooled.overlay.Append(std::move(share.overlay), say);
      });
  return pooled;
}

}  // namespace emtrust::cli
