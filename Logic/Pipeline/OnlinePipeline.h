#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IGTL/Messages.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/SceneSink.h"
#include "Vision/BScanOverlay.h"

namespace emtrust {

// Contract names of what the pipeline publishes (ARCHITECTURE §1, README "emtrust run").
namespace outputs {
inline constexpr const char* kShaftToTracker = "ShaftToTracker";
inline constexpr const char* kTipToTracker = "TipToTracker";
inline constexpr const char* kTipRedundToTracker = "TipRedundToTracker";
inline constexpr const char* kTipVisionToTracker = "TipVisionToTracker";
inline constexpr const char* kImageToTracker = "ImageToTracker";
inline constexpr const char* kOverlay = "Overlay";
inline constexpr const char* kUltrasound = "Ultrasound";
inline constexpr const char* kDistrust = "Distrust";
inline constexpr const char* kDistrustTranslation = "DistrustTranslation_mm";
inline constexpr const char* kDistrustRotation = "DistrustRotation_deg";
// With a bending calibration (TipEstimator):
inline constexpr const char* kTipModelToTracker = "TipModelToTracker";
inline constexpr const char* kTipFusedToTracker = "TipFusedToTracker";
inline constexpr const char* kTipDistrust = "TipDistrust_mm";
inline constexpr const char* kTipFusedSigma = "TipFusedSigma_mm";
}  // namespace outputs

// What the vision-based correction sees of one laparoscope frame.
struct VisionFrame {
  double time_s = 0.0;        // common time base
  const Rgb8Image* frame;     // before the overlay is drawn into it
  const CameraModel* camera;  // for the frame's size
  Rigid3 cameraToTracker = Rigid3::Identity();
  const SampleResult* latest;  // the newest EM sample's result
};
// The seam for the vision-based correction (Feuerstein et al. 2008, eq. 5-6): given a frame,
// the tip pose it finds, or nothing. Without a hook, or when it finds nothing,
// TipVisionToTracker is not published and no state is CORRECTED.
using VisionCorrection = std::function<std::optional<Rigid3>(const VisionFrame&)>;

// The online logic of ARCHITECTURE §2 without sockets: the host feeds it decoded messages and
// the time of its own clock, and it publishes into a SceneSink.
//  - TRANSFORM ShaftBodyToTracker, EmBodyToTracker, LapBodyToTracker (optical device) and
//    ShaftToEmTracker, TipToEmTracker (EM device) get their device's time offset; every EM
//    sample is evaluated (DistrustMonitor: optical poses interpolated at its time, distrust,
//    state, redundancy correction) and published with ShaftToTracker, TipToTracker,
//    TipRedundToTracker, ImageToTracker (from the selected tip: raw when OK, corrected when
//    DISTORTED) and the distrust scalars, then its state; an UNKNOWN sample only with its state.
//    With a bending calibration, each evaluated sample also goes through the TipEstimator:
//    TipModelToTracker and the TipDistrust_mm and TipFusedSigma_mm scalars are published (NaN
//    where no estimate of the tip fits the model), TipFusedToTracker only where one does; a
//    flagged sample is CORRECTED, shown by its fused tip, only where that is certain enough;
//    a frame's vision-corrected tip joins the fusion of the next EM sample within 30 ms of it.
//  - IMAGE `ultrasoundImageName` (8-bit grey) is published as `Ultrasound` with ImageToTracker
//    at its own time; IMAGE `videoImageName` (grey or RGB) as `Overlay`, the latest B-scan drawn
//    into it through the camera, outlined in the colour of its state. While UNKNOWN for want of
//    the shaft body, the B-scan is placed by the raw tip and outlined grey and dashed: shown,
//    not verified.
//  - Tick() reports UNKNOWN every staleReportInterval_s while a needed stream (the shaft sensor
//    or either optical body) has been silent for longer than staleLimit_s by the host's clock.
// After the first frames of each size, nothing is allocated per sample or frame.
//
// Threads: the tracking half (TRANSFORM messages, Tick) and the image half (IMAGE messages: the
// B-scan's placement, the overlay, the vision-based correction) may each run on a thread of its
// own, so that no video frame delays an EM sample. The tracking half publishes into `sink`, the
// image half into `imageSink` (the same sink when not given), each from its own thread; what the
// image half needs of the tracking (the optical poses of the laparoscope, the tip shown, the
// latest state, the streams' arrival times) it takes under a lock held for a copy.
class OnlinePipeline {
 public:
  OnlinePipeline(OnlineSettings settings, SceneSink* sink, SceneSink* imageSink = nullptr);

  void SetVisionCorrection(VisionCorrection correction) { vision_ = std::move(correction); }

  // `now_s`: the host's clock when the message was taken off the queue (seconds, any origin,
  // never going back). Messages with other names are ignored.
  void OnMessage(const Message& message, double now_s);
  // Evaluates an EM sample still waiting for its tip and reports staleness; call after each
  // batch of messages and whenever the queue is empty.
  void Tick(double now_s);

  // Changes the decision while running (the tracking thread's call): the next EM sample is
  // evaluated with this threshold, weight and redundancy method (the calibrations and time
  // offsets are kept), and the stale limit applies from now on.
  void Retune(double threshold, double rotationWeight_mmPerDeg, RedundancyMethod method,
              double staleLimit_s);
  // With a bending calibration, the same for the tip estimator: the threshold on
  // TipDistrust_mm and the fused tip's σ limit (TipEstimator::Retune); else nothing.
  void RetuneTip(double threshold_mm, double maxFusedSigma_mm) {
    if (tipEstimator_) tipEstimator_->Retune(threshold_mm, maxFusedSigma_mm);
  }

  // Any thread.
  std::uint64_t evaluatedSamples() const { return evaluatedSamples_.load(); }
  // Out of order, bad images.
  std::uint64_t skippedMessages() const { return skippedMessages_.load(); }
  // The tracking thread's (or a single-threaded host's) view of the newest EM sample.
  const SampleResult& latest() const { return latest_; }

 private:
  enum Stream { kShaftSensor, kShaftBody, kEmBody, kStreamCount };
  struct PendingEm {
    bool shaft = false;
    bool tip = false;
    double time_s = 0.0;
    double arrival_s = 0.0;  // host clock
    Rigid3 shaftToEmTracker = Rigid3::Identity();
    Rigid3 tipToEmTracker = Rigid3::Identity();
  };
  struct BScan {
    bool present = false;
    double time_s = 0.0;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;
    bool placed = false;  // its tip pose was known
    Rigid3 imageToTracker = Rigid3::Identity();
    TrustState state = TrustState::kUnknown;
  };

  // What the image half takes of the tracking for one frame, under the lock.
  struct FrameContext {
    bool lapKnown = false;
    Rigid3 lapBodyToTracker = Rigid3::Identity();
    AlignedPose telescope;
    bool stale = false;
  };

  void OnTransform(const TransformMessage& message, double now_s);
  void OnEmTransform(bool shaft, double time_s, const Rigid3& pose, double now_s);
  void OnUltrasound(const ImageMessage& message);
  void OnVideo(const ImageMessage& message, double now_s);
  FrameContext TakeFrameContext(double time_s, double now_s);
  Rigid3 CameraToLapBodyAt(const FrameContext& context) const;
  void EvaluatePending(double now_s);
  void Publish(const SampleResult& result);
  bool Stale(double now_s, char* reason, std::size_t size) const;
  bool CopyVideoFrame(const ImageMessage& message);
  Rigid3 ImageToTracker(const Rigid3& tipToTracker) const;
  // The tip a host shows for a sample: raw when OK or UNKNOWN, the fused tip when CORRECTED by
  // it, when DISTORTED the redundancy-corrected one without a bending calibration and the raw
  // one with it.
  static const Rigid3& Shown(const SampleResult& result);

  const OnlineSettings settings_;
  SceneSink* sink_;
  SceneSink* imageSink_;

  // The tracking half's own.
  DistrustMonitor monitor_;
  std::optional<TipEstimator> tipEstimator_;
  PendingEm pending_;
  double lastEmTime_s_;
  double lastStaleReport_s_;
  bool tipSeen_ = false;  // once a tip sensor has reported, an EM sample waits for its tip

  // Written by the tracking half, read by both, under `shared_`.
  mutable std::mutex shared_;
  PoseTrack lapBodyToTracker_;
  PoseTrack telescopeToTracker_;
  PoseTrack selectedTipToTracker_;  // common time base: the tip shown, per EM sample
  std::array<double, kStreamCount> lastArrival_s_;
  double staleLimit_s_;
  SampleResult latest_;
  // The vision-corrected tip of the newest frame, for the fused tip of the next EM sample within
  // kVisionForFusion_s of the frame (used once).
  struct VisionTip {
    bool fresh = false;
    double time_s = 0.0;
    Rigid3 tipToTracker = Rigid3::Identity();
  };
  VisionTip visionTip_;

  // The image half's own.
  std::optional<BScanOverlay> overlay_;
  VisionCorrection vision_;
  BScan bscan_;
  Rgb8Image frame_;
  SampleResult frameLatest_;  // the newest EM sample as the frame being drawn saw it

  std::atomic<std::uint64_t> evaluatedSamples_{0};
  std::atomic<std::uint64_t> skippedMessages_{0};
};

}  // namespace emtrust
