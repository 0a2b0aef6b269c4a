#include "Report/RecordingEvaluation.h"

#include <algorithm>
#include <limits>

namespace emtrust {

bool ParseGroundTruth(const std::string& text, GroundTruth* truth) {
  if (text == "auto")
    *truth = GroundTruth::kAuto;
  else if (text == "tipbody")
    *truth = GroundTruth::kTipBody;
  else if (text == "simulator")
    *truth = GroundTruth::kSimulator;
  else
    return false;
  return true;
}

const char* KeyOf(DistrustScore score) {
  switch (score) {
    case DistrustScore::kDistrust:
      return "Distrust";
    case DistrustScore::kTranslation:
      return "DistrustTranslation_mm";
    case DistrustScore::kRotation:
      return "DistrustRotation_deg";
    case DistrustScore::kTipDistrust:
      return "TipDistrust_mm";
  }
  return "";
}

const char* TitleOf(DistrustScore score) {
  switch (score) {
    case DistrustScore::kDistrust:
      return "delta = |t| + w * angle (eq. 2)";
    case DistrustScore::kTranslation:
      return "translation |t| of the loop (mm)";
    case DistrustScore::kRotation:
      return "rotation angle of the loop (deg)";
    case DistrustScore::kTipDistrust:
      return "the tip's own distrust (mm)";
  }
  return "";
}

double ScoreOf(const EvaluatedSample& sample, DistrustScore score) {
  switch (score) {
    case DistrustScore::kDistrust:
      return sample.distrust.value;
    case DistrustScore::kTranslation:
      return sample.distrust.translation_mm;
    case DistrustScore::kRotation:
      return sample.distrust.rotation_deg;
    case DistrustScore::kTipDistrust:
      return sample.tipDistrust_mm;
  }
  return sample.distrust.value;
}

EvaluationPool::EvaluationPool(GroundTruth truth, std::optional<Rigid3> tipToTipBody)
    : truth_(truth), tipToTipBody_(std::move(tipToTipBody)) {}

void EvaluationPool::StartRecording(const Sequence& recording, const DistrustSettings& distrust) {
  previous_.reset();
  maxPoseGap_s_ = distrust.maxPoseGap_s;
  tipBodies_.emplace(recording.frameCount() + 1, distrust.opticalTimeOffset_s);
  double previous_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const SequenceFrame& frame = recording.frame(i);
    const SequenceTransform* body = FindTransform(frame, names::kTipBodyToTracker);
    if (body == nullptr || !(frame.timestamp_s > previous_s)) continue;  // as the detector skips
    previous_s = frame.timestamp_s;
    Rigid3 pose = Rigid3::Identity();
    const bool rigid = TryMakeRigid(body->matrix, RigidTolerance(), &pose, nullptr);
    tipBodies_->Add(frame.timestamp_s, pose, rigid ? body->status : TransformStatus::kInvalid);
  }
}

bool EvaluationPool::TruthOf(const FrameDetection& detection, Eigen::Vector3d* tip_mm) {
  if (truth_ != GroundTruth::kSimulator && tipToTipBody_ && tipBodies_) {
    const AlignedPose body = tipBodies_->At(detection.sample.time_s, maxPoseGap_s_);
    if (body.ok()) {
      *tip_mm = (body.pose * *tipToTipBody_).translation();
      ++fromTipBody_;
      return true;
    }
  }
  if (truth_ != GroundTruth::kTipBody && detection.tipTrueToTracker != nullptr) {
    *tip_mm = detection.tipTrueToTracker->translation();
    ++fromSimulator_;
    return true;
  }
  return false;
}

void EvaluationPool::Add(const FrameDetection& detection) {
  const SampleResult& sample = detection.sample;
  if (sample.state == TrustState::kUnknown) {
    ++unknown_;
    return;
  }
  Eigen::Vector3d truth_mm;
  if (!sample.hasTip || !TruthOf(detection, &truth_mm)) {
    ++withoutTruth_;
    return;
  }
  const std::string* distortion = FindField(detection.frame->fields, "Distortion");
  EvaluatedSample evaluated{distortion ? *distortion : "all", sample.state != TrustState::kOk,
                            sample.distrust, (sample.tipToTracker.translation() - truth_mm).norm(),
                            (sample.tipRedundToTracker.translation() - truth_mm).norm()};
  if (sample.hasModel) {
    ++withModel_;
    evaluated.withModel = true;
    evaluated.state = sample.state;
    evaluated.tipFitsModel = sample.tipFitsModel;
    evaluated.tipModelError_mm = (sample.tipModelToTracker.translation() - truth_mm).norm();
    evaluated.tipShownError_mm = evaluated.tipError_mm;
    evaluated.tipDistrust_mm = sample.tipDistrust_mm;
    if (sample.hasFused) {
      evaluated.tipFusedError_mm = (sample.tipFusedToTracker.translation() - truth_mm).norm();
      evaluated.tipFusedSigma_mm = sample.tipFusedSigma_mm;
      if (sample.state == TrustState::kCorrected)
        evaluated.tipShownError_mm = evaluated.tipFusedError_mm;
    }
  }
  samples_.push_back(evaluated);
  // Errors, not positions: their change between samples is the estimate's jitter.
  const Previous current{truth_mm, sample.tipToTracker.translation() - truth_mm,
                         sample.tipFusedToTracker.translation() - truth_mm, sample.hasFused};
  if (previous_ && (truth_mm - previous_->truth_mm).norm() < kHeldMotion_mm) {
    jitterRaw_mm_.push_back((current.raw_mm - previous_->raw_mm).norm());
    if (current.hasModel && previous_->hasModel) {
      jitterFused_mm_.push_back((current.fused_mm - previous_->fused_mm).norm());
    }
  }
  previous_ = current;
}

void EvaluationPool::Append(EvaluationPool&& later) {
  samples_.insert(samples_.end(), later.samples_.begin(), later.samples_.end());
  unknown_ += later.unknown_;
  withoutTruth_ += later.withoutTruth_;
  fromTipBody_ += later.fromTipBody_;
  fromSimulator_ += later.fromSimulator_;
  withModel_ += later.withModel_;
  jitterRaw_mm_.insert(jitterRaw_mm_.end(), later.jitterRaw_mm_.begin(), later.jitterRaw_mm_.end());
  jitterFused_mm_.insert(jitterFused_mm_.end(), later.jitterFused_mm_.begin(),
                         later.jitterFused_mm_.end());
  previous_.reset();  // a recording's last sample and the next one's first are no pair
  later = EvaluationPool(later.truth_, later.tipToTipBody_);
}

JitterStatistics EvaluationPool::jitter() const {
  JitterStatistics jitter;
  for (const double change_mm : jitterRaw_mm_) jitter.raw.Add(change_mm);
  for (const double change_mm : jitterFused_mm_) jitter.fused.Add(change_mm);
  return jitter;
}

DetectionTable TipDetectionAt(const std::vector<EvaluatedSample>& samples, double threshold_mm,
                              double errorLimit_mm) {
  DetectionTable table(errorLimit_mm);
  for (const EvaluatedSample& s : samples) {
    if (!s.hasModel()) continue;
    table.Add(s.distortion, s.TipFlagged(threshold_mm), s.tipError_mm,
              s.hasFused() ? s.tipFusedError_mm : s.tipError_mm);
  }
  return table;
}

ShownTipStatistics ShownTipOf(const std::vector<EvaluatedSample>& samples) {
  ShownTipStatistics shown;
  for (const EvaluatedSample& s : samples) {
    if (!s.hasModel()) continue;
    ++shown.samples;
    const double excess_mm = s.tipShownError_mm - s.tipError_mm;
    shown.worseBy3mm += excess_mm > 3.0;
    shown.worseBy10mm += excess_mm > 10.0;
    shown.worstExcess_mm =
        shown.samples == 1 ? excess_mm : std::max(shown.worstExcess_mm, excess_mm);
    if (s.state != TrustState::kCorrected) continue;
    ++shown.corrected;
    shown.correctedWithin3Sigma += s.tipFusedError_mm <= 3.0 * s.tipFusedSigma_mm;
  }
  return shown;
}

DetectionTable DetectionAt(const std::vector<EvaluatedSample>& samples, double threshold,
                           double errorLimit_mm) {
  DetectionTable table(errorLimit_mm);
  for (const EvaluatedSample& s : samples) {
    table.Add(s.distortion, s.distrust.value > threshold, s.tipError_mm, s.tipRedundError_mm);
  }
  return table;
}

std::vector<RocSummary> RocOf(const std::vector<EvaluatedSample>& samples,
                              const std::vector<double>& criteria_mm, DistrustScore score) {
  std::vector<ScoredError> scored;
  scored.reserve(samples.size());
  for (const EvaluatedSample& s : samples) {
    if (score == DistrustScore::kTipDistrust && !s.hasModel()) continue;
    scored.push_back({ScoreOf(s, score), s.tipError_mm});
  }
  return ComputeRocs(scored, criteria_mm);
}

}  // namespace emtrust
