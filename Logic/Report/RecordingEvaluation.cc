#include "Report/RecordingEvaluation.h"

namespace emtrust {

void EvaluationPool::Add(const FrameDetection& detection) {
  const SampleResult& sample = detection.sample;
  if (sample.state == TrustState::kUnknown) {
    ++unknown_;
    return;
  }
  if (!sample.hasTip || detection.tipTrueToTracker == nullptr) {
    ++withoutTruth_;
    return;
  }
  const Eigen::Vector3d truth = detection.tipTrueToTracker->translation();
  const std::string* distortion = FindField(detection.frame->fields, "Distortion");
  samples_.push_back({distortion ? *distortion : "all", sample.state == TrustState::kDistorted,
                      sample.distrust.value, (sample.tipToTracker.translation() - truth).norm(),
                      (sample.tipRedundToTracker.translation() - truth).norm()});
}

DetectionTable DetectionAt(const std::vector<EvaluatedSample>& samples, double threshold,
                           double errorLimit_mm) {
  DetectionTable table(errorLimit_mm);
  for (const EvaluatedSample& s : samples) {
    table.Add(s.distortion, s.distrust > threshold, s.tipError_mm, s.tipRedundError_mm);
  }
  return table;
}

std::vector<RocSummary> RocOf(const std::vector<EvaluatedSample>& samples,
                              const std::vector<double>& criteria_mm) {
  std::vector<ScoredError> scored;
  scored.reserve(samples.size());
  for (const EvaluatedSample& s : samples) scored.push_back({s.distrust, s.tipError_mm});
  return ComputeRocs(scored, criteria_mm);
}

}  // namespace emtrust
