#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace emtrust {

// The paper's criteria of Table 2: tip errors of at least 2.5, 5, 7.5 and 10 mm.
inline constexpr std::array<double, 4> kPaperRocCriteria_mm{2.5, 5.0, 7.5, 10.0};

// One EM sample as the receiver operating characteristic sees it: the detector's score (a
// distrust value) and the true error it should predict (the tip's, mm).
struct ScoredError {
  double score = 0.0;
  double error_mm = 0.0;
};

// One operating point: the samples scored at least `threshold` are flagged.
struct RocPoint {
  double threshold = std::numeric_limits<double>::infinity();  // +inf: nothing flagged
  double truePositiveRate = 0.0;                               // sensitivity, TPR
  double falsePositiveRate = 0.0;                              // 1 − specificity
  std::size_t truePositives = 0;  // the counts the rates come from, for exact comparisons
  std::size_t falsePositives = 0;
};

// The paper's ROC key figures (Feuerstein et al. 2008, Table 2 and Figure 6) for predicting
// errors of at least `criterion_mm`. A sample is positive when its error is at least the
// criterion, flagged when its score is at least the threshold.
struct RocSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double criterion_mm = 0.0;
  std::size_t positives = 0;
  std::size_t negatives = 0;
  // From (0, 0) at threshold +inf, one point per distinct score, highest first, to (1, 1). A
  // group of tied scores moves along one straight segment, so ties count half in the AUC (the
  // Mann–Whitney statistic). Empty when either class is empty (the rates are undefined).
  std::vector<RocPoint> curve;
  double auc = kNaN;  // trapezoids under the curve
  // Youden's index J = TPR + SPC − 1 (eq. 12) at its maximum over the curve; of equal maxima the
  // highest threshold (the fewest alarms).
  double jMax = kNaN;
  double threshold = kNaN;  // δ_thresh of J_max
  double truePositiveRate = kNaN;
  double specificity = kNaN;
  // At that threshold, the most extreme wrong classifications (the paper's FP_min and FN_max):
  // the smallest error among the samples flagged though below the criterion, and the largest
  // among those passed though at or above it; NaN when there are none.
  double falsePositiveMin_mm = kNaN;
  double falseNegativeMax_mm = kNaN;
};

// The ROC of `samples` for `criterion_mm`. Scores and errors must be finite (a sample without a
// distrust, an UNKNOWN one, is left out by the caller). O(n log n).
RocSummary ComputeRoc(std::vector<ScoredError> samples, double criterion_mm);
// One ROC per criterion, in order.
std::vector<RocSummary> ComputeRocs(const std::vector<ScoredError>& samples,
                                    const std::vector<double>& criteria_mm);

}  // namespace emtrust
