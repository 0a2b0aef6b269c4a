// The paper's ROC key figures (Table 2): hand-computed small cases (ties, one class only, one
// threshold) and, on seeded random data, against independent computations — the Mann–Whitney
// count over all pairs for the AUC, every threshold tried directly for J_max, FP_min, FN_max.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "Core/Tracking/Roc.h"

namespace emtrust {
namespace {

TEST(Roc, AHandComputedCase) {
  // Positives (error ≥ 2.5) at scores 0.9, 0.7, 0.5; negatives at 0.8, 0.6, 0.4.
  const RocSummary roc =
      ComputeRoc({{0.9, 5}, {0.8, 1}, {0.7, 4}, {0.6, 0.5}, {0.5, 3}, {0.4, 1}}, 2.5);
  EXPECT_EQ(roc.positives, 3u);
  EXPECT_EQ(roc.negatives, 3u);
  ASSERT_EQ(roc.curve.size(), 7u);
  EXPECT_TRUE(std::isinf(roc.curve.front().threshold));
  EXPECT_DOUBLE_EQ(roc.curve[3].truePositiveRate, 2.0 / 3.0);  // threshold 0.7
  EXPECT_DOUBLE_EQ(roc.curve[3].falsePositiveRate, 1.0 / 3.0);
  EXPECT_NEAR(roc.auc, 6.0 / 9.0, 1e-15);
  // J = 1/3 at 0.9, 0.7 and 0.5: the highest threshold is kept.
  EXPECT_NEAR(roc.jMax, 1.0 / 3.0, 1e-15);
  EXPECT_EQ(roc.threshold, 0.9);
  EXPECT_NEAR(roc.truePositiveRate, 1.0 / 3.0, 1e-15);
  EXPECT_EQ(roc.specificity, 1.0);
  EXPECT_TRUE(std::isnan(roc.falsePositiveMin_mm)) << "nothing below 2.5 mm is flagged at 0.9";
  EXPECT_EQ(roc.falseNegativeMax_mm, 4.0);
}

// Tied scores move along one segment, counting half: positives at 2 and 1, negatives at 1 and 0.
TEST(Roc, TiesCountHalf) {
  const RocSummary roc = ComputeRoc({{2, 3}, {1, 3}, {1, 1}, {0, 1}}, 2.5);
  ASSERT_EQ(roc.curve.size(), 4u);
  EXPECT_DOUBLE_EQ(roc.curve[2].truePositiveRate, 1.0);
  EXPECT_DOUBLE_EQ(roc.curve[2].falsePositiveRate, 0.5);
  EXPECT_NEAR(roc.auc, 3.5 / 4.0, 1e-15);
  EXPECT_NEAR(roc.jMax, 0.5, 1e-15);
  EXPECT_EQ(roc.threshold, 2.0);
  EXPECT_EQ(roc.falseNegativeMax_mm, 3.0);
}

TEST(Roc, OneClassOnlyHasNoCurve) {
  for (const double criterion : {0.5, 10.0}) {  // all positive, then all negative
    const RocSummary roc = ComputeRoc({{1, 2}, {2, 3}, {3, 1}}, criterion);
    EXPECT_EQ(roc.positives + roc.negatives, 3u);
    EXPECT_TRUE(roc.curve.empty());
    EXPECT_TRUE(std::isnan(roc.auc));
    EXPECT_TRUE(std::isnan(roc.jMax));
  }
  EXPECT_TRUE(ComputeRoc({}, 2.5).curve.empty());
}

// One score for all: the diagonal, and nothing better than flagging nothing.
TEST(Roc, ASingleThresholdIsTheDiagonal) {
  const RocSummary roc = ComputeRoc({{7, 1}, {7, 5}, {7, 6}}, 2.5);
  ASSERT_EQ(roc.curve.size(), 2u);
  EXPECT_NEAR(roc.auc, 0.5, 1e-15);
  EXPECT_EQ(roc.jMax, 0.0);
  EXPECT_TRUE(std::isinf(roc.threshold));
  EXPECT_EQ(roc.truePositiveRate, 0.0);
  EXPECT_EQ(roc.specificity, 1.0);
  EXPECT_EQ(roc.falseNegativeMax_mm, 6.0);
}

// Equal, or both NaN (no such mistake).
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

struct Direct {
  double jMax = -1.0;
  double threshold = 0.0;
  double fpMin = NAN;
  double fnMax = NAN;
  double scaled = 0.0;  // tp·n − fp·p of the best, in whole numbers
};

// Every distinct score tried as the threshold, highest first, counting the rates directly.
Direct DirectYouden(const std::vector<ScoredError>& samples, double criterion) {
  std::vector<double> thresholds{INFINITY};
  for (const ScoredError& s : samples) thresholds.push_back(s.score);
  std::sort(thresholds.rbegin(), thresholds.rend());
  Direct best;
  for (const double t : thresholds) {
    double tp = 0, fp = 0, p = 0, n = 0;
    for (const ScoredError& s : samples) {
      const bool positive = s.error_mm >= criterion;
      (positive ? p : n) += 1;
      if (s.score >= t) (positive ? tp : fp) += 1;
    }
    // Compared exactly (tp·n − fp·p), as rates in floating point may split equal maxima.
    if (best.jMax < 0 || tp * n - fp * p > best.scaled)
      best = {tp / p - fp / n, t, NAN, NAN, tp * n - fp * p};
  }
  for (const ScoredError& s : samples) {
    const bool flagged = s.score >= best.threshold, positive = s.error_mm >= criterion;
    if (flagged && !positive) best.fpMin = std::fmin(best.fpMin, s.error_mm);
    if (!flagged && positive) best.fnMax = std::fmax(best.fnMax, s.error_mm);
  }
  return best;
}

TEST(Roc, MatchesIndependentComputationsOnRandomData) {
  std::mt19937_64 random(12);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<ScoredError> samples;
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int i = 0; i < 600; ++i) {
      const double error_mm = std::abs(6.0 * noise(random));
      // Scores that follow the error loosely, rounded so that many are tied.
      const double score = std::round(4.0 * (error_mm + 3.0 * noise(random))) / 4.0;
      samples.push_back({score, error_mm});
    }
    const RocSummary roc = ComputeRoc(samples, 5.0);
    double wins = 0.0;
    for (const ScoredError& a : samples) {
      if (a.error_mm < 5.0) continue;
      for (const ScoredError& b : samples) {
        if (b.error_mm >= 5.0) continue;
        wins += a.score > b.score ? 1.0 : a.score == b.score ? 0.5 : 0.0;
      }
    }
    EXPECT_NEAR(roc.auc, wins / double(roc.positives * roc.negatives), 1e-12) << trial;
    const Direct direct = DirectYouden(samples, 5.0);
    EXPECT_NEAR(roc.jMax, direct.jMax, 1e-12) << trial;
    EXPECT_EQ(roc.threshold, direct.threshold) << trial;
    EXPECT_TRUE(Same(roc.falsePositiveMin_mm, direct.fpMin)) << trial;
    EXPECT_TRUE(Same(roc.falseNegativeMax_mm, direct.fnMax)) << trial;
    EXPECT_GT(roc.auc, 0.7) << "the scores carry the error";
  }
}

}  // namespace
}  // namespace emtrust
