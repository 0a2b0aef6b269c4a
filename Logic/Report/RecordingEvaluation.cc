#include "Report/RecordingEvaluation.h"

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

bool EvaluationPool::TruthOf(const FrameDetection& detection, Eigen::Vector3d* tip_mm) {
  if (truth_ != GroundTruth::kSimulator && tipToTipBody_) {
    const SequenceTransform* body = FindTransform(*detection.frame, names::kTipBodyToTracker);
    Rigid3 tipBodyToTracker;
    if (body != nullptr && IsValid(body->status) &&
        TryMakeRigid(body->matrix, RigidTolerance(), &tipBodyToTracker, nullptr)) {
      *tip_mm = (tipBodyToTracker * *tipToTipBody_).translation();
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
    evaluated.tipDistrust_mm = sample.tipDistrust_mm;
    evaluated.tipModelError_mm = (sample.tipModelToTracker.translation() - truth_mm).norm();
    evaluated.tipFusedError_mm = (sample.tipFusedToTracker.translation() - truth_mm).norm();
  }
  samples_.push_back(evaluated);
  // Errors, not positions: their change between samples is the estimate's jitter.
  const Previous current{truth_mm, sample.tipToTracker.translation() - truth_mm,
                         sample.tipFusedToTracker.translation() - truth_mm, sample.hasModel};
  if (previous_ && (truth_mm - previous_->truth_mm).norm() < kHeldMotion_mm) {
    jitter_.raw.Add((current.raw_mm - previous_->raw_mm).norm());
    if (current.hasModel && previous_->hasModel) {
      jitter_.fused.Add((current.fused_mm - previous_->fused_mm).norm());
    }
  }
  previous_ = current;
}

DetectionTable TipDetectionAt(const std::vector<EvaluatedSample>& samples, double threshold_mm,
                              double errorLimit_mm) {
  DetectionTable table(errorLimit_mm);
  for (const EvaluatedSample& s : samples) {
    if (!s.hasModel()) continue;
    table.Add(s.distortion, s.tipDistrust_mm > threshold_mm, s.tipError_mm, s.tipFusedError_mm);
  }
  return table;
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
