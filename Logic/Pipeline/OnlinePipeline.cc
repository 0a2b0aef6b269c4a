#include "Pipeline/OnlinePipeline.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "Pipeline/RecordingDetector.h"

namespace emtrust {

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
// PlusServer sends the transforms of one tracker sample back to back; a tip sample later than
// this (host clock) after its shaft sample is not waited for.
constexpr double kTipWait_s = 0.02;
// A frame's vision-corrected tip joins the fused tip of an EM sample this near it in time (about
// one EM period at PLUS's usual 40 Hz and less than a 25 fps frame interval).
constexpr double kVisionForFusion_s = 0.03;
constexpr const char* kLapBodyToTracker = "LapBodyToTracker";
constexpr const char* kTelescopeToTracker = "TelescopeToTracker";
constexpr const char* kStreamNames[] = {names::kShaftToEmTracker, names::kShaftBodyToTracker,
                                        names::kEmBodyToTracker};

}  // namespace

OnlinePipeline::OnlinePipeline(OnlineSettings settings, SceneSink* sink, SceneSink* imageSink)
    : settings_(std::move(settings)),
      sink_(sink),
      imageSink_(imageSink ? imageSink : sink),
      monitor_(settings_.distrust),
      lastEmTime_s_(kNever),
      lastStaleReport_s_(kNever),
      lapBodyToTracker_(512, settings_.distrust.opticalTimeOffset_s),
      telescopeToTracker_(512, settings_.distrust.opticalTimeOffset_s),
      selectedTipToTracker_(512, 0.0),
      staleLimit_s_(settings_.staleLimit_s) {
  lastArrival_s_.fill(kNever);
  if (settings_.tip) tipEstimator_.emplace(*settings_.tip);
  if (settings_.camera && settings_.cameraToLapBody && settings_.imageToTip) {
    overlay_.emplace(*settings_.camera, settings_.overlay);
  }
}

void OnlinePipeline::OnMessage(const Message& message, double now_s) {
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    OnTransform(*transform, now_s);
  } else if (const auto* image = std::get_if<ImageMessage>(&message)) {
    if (image->deviceName == settings_.ultrasoundImageName) OnUltrasound(*image);
    if (image->deviceName == settings_.videoImageName) OnVideo(*image, now_s);
  }
}

void OnlinePipeline::Retune(double threshold, double rotationWeight_mmPerDeg,
                            RedundancyMethod method, double staleLimit_s) {
  DistrustSettings distrust = monitor_.settings();
  distrust.threshold = threshold;
  distrust.rotationWeight_mmPerDeg = rotationWeight_mmPerDeg;
  distrust.redundancyMethod = method;
  monitor_.Retune(distrust);
  std::lock_guard<std::mutex> lock(shared_);
  staleLimit_s_ = staleLimit_s;
}

void OnlinePipeline::OnTransform(const TransformMessage& message, double now_s) {
  const std::string& name = message.deviceName;
  const double t = message.timestamp_s;
  bool accepted = true;
  if (name == names::kShaftBodyToTracker) {
    accepted = monitor_.AddShaftBodyToTracker(t, message.transform, TransformStatus::kOk);
    std::lock_guard<std::mutex> lock(shared_);
    lastArrival_s_[kShaftBody] = now_s;
  } else if (name == names::kEmBodyToTracker) {
    accepted = monitor_.AddEmBodyToTracker(t, message.transform, TransformStatus::kOk);
    std::lock_guard<std::mutex> lock(shared_);
    lastArrival_s_[kEmBody] = now_s;
  } else if (name == kLapBodyToTracker) {
    std::lock_guard<std::mutex> lock(shared_);
    accepted = lapBodyToTracker_.Add(t, message.transform, TransformStatus::kOk);
  } else if (name == kTelescopeToTracker) {
    std::lock_guard<std::mutex> lock(shared_);
    accepted = telescopeToTracker_.Add(t, message.transform, TransformStatus::kOk);
  } else if (name == names::kShaftToEmTracker || name == names::kTipToEmTracker) {
    OnEmTransform(name == names::kShaftToEmTracker, t + settings_.emTimeOffset_s, message.transform,
                  now_s);
  }
  if (!accepted) ++skippedMessages_;
}

void OnlinePipeline::OnEmTransform(bool shaft, double time_s, const Rigid3& pose, double now_s) {
  if ((pending_.shaft || pending_.tip) && pending_.time_s != time_s) EvaluatePending(now_s);
  if (!shaft) tipSeen_ = true;
  if (time_s <= lastEmTime_s_) {
    ++skippedMessages_;
    return;
  }
  pending_.time_s = time_s;
  pending_.arrival_s = now_s;
  if (shaft) {
    {
      std::lock_guard<std::mutex> lock(shared_);
      lastArrival_s_[kShaftSensor] = now_s;
    }
    pending_.shaft = true;
    pending_.shaftToEmTracker = pose;
  } else {
    pending_.tip = true;
    pending_.tipToEmTracker = pose;
  }
  if (pending_.shaft && (pending_.tip || !tipSeen_)) EvaluatePending(now_s);
}

void OnlinePipeline::EvaluatePending(double now_s) {
  const PendingEm sample = pending_;
  pending_ = PendingEm{};
  if (!sample.shaft) return;
  {
    std::lock_guard<std::mutex> lock(shared_);
    monitor_.Evaluate(sample.time_s, sample.shaftToEmTracker, TransformStatus::kOk,
                      sample.tip ? &sample.tipToEmTracker : nullptr, TransformStatus::kOk,
                      &latest_);
    char reason[sizeof latest_.reason];
    if (latest_.state != TrustState::kUnknown && Stale(now_s, reason, sizeof reason)) {
      latest_.state = TrustState::kUnknown;
      std::memcpy(latest_.reason, reason, sizeof reason);
    }
    if (tipEstimator_) {
      const bool vision =
          visionTip_.fresh && std::abs(visionTip_.time_s - sample.time_s) <= kVisionForFusion_s;
      tipEstimator_->Update(&latest_, vision ? &visionTip_.tipToTracker : nullptr);
      if (vision) visionTip_.fresh = false;
    }
    // An UNKNOWN sample with a tip places the B-scan by the raw tip, outlined as unverified.
    if (latest_.hasTip)
      selectedTipToTracker_.Add(sample.time_s, Shown(latest_), TransformStatus::kOk);
  }
  lastEmTime_s_ = sample.time_s;
  ++evaluatedSamples_;
  Publish(latest_);
}

void OnlinePipeline::Publish(const SampleResult& result) {
  const double t = result.time_s;
  if (result.state != TrustState::kUnknown) {
    sink_->SetTransform(outputs::kShaftToTracker, result.shaftToTracker, t);
    sink_->SetScalar(outputs::kDistrust, result.distrust.value, t);
    sink_->SetScalar(outputs::kDistrustTranslation, result.distrust.translation_mm, t);
    sink_->SetScalar(outputs::kDistrustRotation, result.distrust.rotation_deg, t);
    if (result.hasTip) {
      sink_->SetTransform(outputs::kTipToTracker, result.tipToTracker, t);
      sink_->SetTransform(outputs::kTipRedundToTracker, result.tipRedundToTracker, t);
      if (result.hasModel) {
        sink_->SetTransform(outputs::kTipModelToTracker, result.tipModelToTracker, t);
        if (result.hasFused)
          sink_->SetTransform(outputs::kTipFusedToTracker, result.tipFusedToTracker, t);
        sink_->SetScalar(outputs::kTipDistrust, result.tipDistrust_mm, t);
        sink_->SetScalar(outputs::kTipFusedSigma, result.tipFusedSigma_mm, t);
      }
      if (settings_.imageToTip) {
        sink_->SetTransform(outputs::kImageToTracker, ImageToTracker(Shown(result)), t);
      }
    }
  }
  sink_->SetState(result.state, result.reason, t);
}

void OnlinePipeline::Tick(double now_s) {
  if (pending_.shaft && now_s - pending_.arrival_s >= kTipWait_s) EvaluatePending(now_s);
  char reason[sizeof latest_.reason];
  bool stale;
  {
    std::lock_guard<std::mutex> lock(shared_);
    stale = Stale(now_s, reason, sizeof reason);
  }
  if (!stale) {
    lastStaleReport_s_ = kNever;
    return;
  }
  if (now_s - lastStaleReport_s_ < settings_.staleReportInterval_s) return;
  lastStaleReport_s_ = now_s;
  sink_->SetState(TrustState::kUnknown, reason, now_s);
}

bool OnlinePipeline::Stale(double now_s, char* reason, std::size_t size) const {
  for (int s = 0; s < kStreamCount; ++s) {
    if (lastArrival_s_[s] == kNever) {
      std::snprintf(reason, size, "%s not received yet", kStreamNames[s]);
      return true;
    }
    const double silence_s = now_s - lastArrival_s_[s];
    if (silence_s > staleLimit_s_) {
      std::snprintf(reason, size, "%s silent for %.3f s (limit %.3f s)", kStreamNames[s], silence_s,
                    staleLimit_s_);
      return true;
    }
  }
  return false;
}

const Rigid3& OnlinePipeline::Shown(const SampleResult& result) {
  if (result.state == TrustState::kCorrected && result.hasFused) return result.tipFusedToTracker;
  // With a bending calibration the redundancy-corrected tip is one of the fused tip's estimates:
  // a flagged sample it could not vouch for shows the raw tip, in red.
  if (result.state == TrustState::kDistorted && !result.hasModel) return result.tipRedundToTracker;
  return result.tipToTracker;
}

Rigid3 OnlinePipeline::ImageToTracker(const Rigid3& tipToTracker) const {
  return tipToTracker * settings_.imageToTip->imageToTip;
}

}  // namespace emtrust
