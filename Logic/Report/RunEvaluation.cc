#include "Report/RunEvaluation.h"

#include <cmath>
#include <limits>

namespace emtrust {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ErrorOf(const std::optional<Eigen::Vector3d>& tip_mm,
               const std::optional<Eigen::Vector3d>& truth_mm) {
  return tip_mm && truth_mm ? (*tip_mm - *truth_mm).norm() : kNaN;
}

}  // namespace

RunEvaluation EvaluateRun(const std::vector<ResultRow>& rows, const TruthTrack* truth,
                          double errorLimit_mm, double deltaThreshold) {
  RunEvaluation evaluation{
      DetectionTable(errorLimit_mm), DetectionTable(errorLimit_mm), {}, 0, {}, {}, {}, {}, {}, {}};
  double lastSampleError_mm = kNaN;
  for (const ResultRow& row : rows) {
    const TrustStatus& status = row.status;
    ++evaluation.statusCounts[int(status.state)];
    std::optional<Eigen::Vector3d> true_mm;
    const TruthSample* sample = nullptr;
    const bool frame = status.state == TrustState::kCorrected && !row.correctedByFusion;
    if (truth != nullptr && frame) {
      true_mm = truth->TipAt(status.time_s);
    } else if (truth != nullptr && (sample = truth->SampleAt(status.time_s)) != nullptr) {
      true_mm = sample->tipTrue_mm;
    }
    StatusPoint point{status.time_s,
                      status.state,
                      status.distrust,
                      ErrorOf(row.tip_mm, true_mm),
                      ErrorOf(row.shownTip_mm, true_mm),
                      status.tipDistrust_mm};
    evaluation.points.push_back(point);
    if (frame) {
      if (true_mm && row.shownTip_mm && !std::isnan(lastSampleError_mm)) {
        evaluation.visionBefore.Add(lastSampleError_mm);
        evaluation.visionAfter.Add(point.shownError_mm);
      }
      continue;
    }
    lastSampleError_mm = point.tipError_mm;
    if (status.state == TrustState::kUnknown || !row.tip_mm || !row.shownTip_mm) continue;
    if (sample == nullptr) {
      ++evaluation.samplesWithoutTruth;
      continue;
    }
    evaluation.table.Add(sample->distortion, status.state != TrustState::kOk, point.tipError_mm,
                         point.shownError_mm);
    if (std::isfinite(deltaThreshold) && std::isfinite(status.distrust)) {
      // δ's table corrects as the paper does, by redundancy, whatever the state showed.
      evaluation.deltaTable.Add(sample->distortion, status.distrust > deltaThreshold,
                                point.tipError_mm, ErrorOf(row.redundTip_mm, true_mm));
    }
    if (std::isfinite(status.distrust))
      evaluation.scored.push_back({status.distrust, point.tipError_mm});
    if (row.modelTip_mm) {
      evaluation.estimators.Add(
          sample->distortion,
          {point.tipError_mm, ErrorOf(row.redundTip_mm, true_mm), ErrorOf(row.modelTip_mm, true_mm),
           ErrorOf(row.fusedTip_mm, true_mm), point.shownError_mm, status.tipFusedSigma_mm});
      if (std::isfinite(status.tipDistrust_mm))
        evaluation.scoredByTip.push_back({status.tipDistrust_mm, point.tipError_mm});
    }
  }
  return evaluation;
}

}  // namespace emtrust
