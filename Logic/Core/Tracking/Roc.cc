#include "Core/Tracking/Roc.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

namespace {

// The curve from the samples sorted by descending score: cumulative true and false positives
// after each group of equal scores.
std::vector<RocPoint> Curve(const std::vector<ScoredError>& sorted, double criterion_mm,
                            std::size_t positives, std::size_t negatives) {
  std::vector<RocPoint> curve{RocPoint{}};
  std::size_t truePositives = 0;
  std::size_t falsePositives = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    const double score = sorted[i].score;
    for (; i < sorted.size() && sorted[i].score == score; ++i) {
      (sorted[i].error_mm >= criterion_mm ? truePositives : falsePositives) += 1;
    }
    curve.push_back({score, double(truePositives) / double(positives),
                     double(falsePositives) / double(negatives), truePositives, falsePositives});
  }
  return curve;
}

double AreaUnder(const std::vector<RocPoint>& curve) {
  double area = 0.0;
  for (std::size_t k = 1; k < curve.size(); ++k) {
    area += 0.5 * (curve[k].falsePositiveRate - curve[k - 1].falsePositiveRate) *
            (curve[k].truePositiveRate + curve[k - 1].truePositiveRate);
  }
  return area;
}

// The worst mistakes at `threshold` (RocSummary::falsePositiveMin_mm, falseNegativeMax_mm).
void ExtremeMistakes(const std::vector<ScoredError>& samples, RocSummary* summary) {
  for (const ScoredError& s : samples) {
    const bool flagged = s.score >= summary->threshold;
    const bool positive = s.error_mm >= summary->criterion_mm;
    if (flagged && !positive) {
      summary->falsePositiveMin_mm = std::fmin(summary->falsePositiveMin_mm, s.error_mm);
    } else if (!flagged && positive) {
      summary->falseNegativeMax_mm = std::fmax(summary->falseNegativeMax_mm, s.error_mm);
    }
  }
}

}  // namespace

RocSummary ComputeRoc(std::vector<ScoredError> samples, double criterion_mm) {
  RocSummary summary;
  summary.criterion_mm = criterion_mm;
  for (const ScoredError& s : samples) {
    (s.error_mm >= criterion_mm ? summary.positives : summary.negatives) += 1;
  }
  if (summary.positives == 0 || summary.negatives == 0) return summary;
  std::sort(samples.begin(), samples.end(),
            [](const ScoredError& a, const ScoredError& b) { return a.score > b.score; });
  summary.curve = Curve(samples, criterion_mm, summary.positives, summary.negatives);
  summary.auc = AreaUnder(summary.curve);
  // J = TP/P − FP/N compared exactly, as TP·N − FP·P in integers: equal maxima stay equal, and
  // strictly greater keeps the highest threshold of them. The first point flags nothing (J = 0).
  const auto scaledJ = [&](const RocPoint& p) {
    return static_cast<long long>(p.truePositives * summary.negatives) -
           static_cast<long long>(p.falsePositives * summary.positives);
  };
  const RocPoint* best = &summary.curve.front();
  for (const RocPoint& point : summary.curve) {
    if (scaledJ(point) > scaledJ(*best)) best = &point;
  }
  summary.jMax = best->truePositiveRate - best->falsePositiveRate;
  summary.threshold = best->threshold;
  summary.truePositiveRate = best->truePositiveRate;
  summary.specificity = 1.0 - best->falsePositiveRate;
  ExtremeMistakes(samples, &summary);
  return summary;
}

std::vector<RocSummary> ComputeRocs(const std::vector<ScoredError>& samples,
                                    const std::vector<double>& criteria_mm) {
  std::vector<RocSummary> rocs;
  for (const double criterion : criteria_mm) rocs.push_back(ComputeRoc(samples, criterion));
  return rocs;
}

}  // namespace emtrust
