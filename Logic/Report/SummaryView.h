#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace emtrust {

// The numbers of an evaluation's summary.json (HtmlReport.h has its layout), checked and read
// for the report page. A number the summary leaves out or holds as null is NaN.
struct DetectionRowView {
  std::string distortion;
  double samples, truePositive, falsePositive, trueNegative, falseNegative, correct;
  double tipRms_mm, tipCorrectedRms_mm;
};
struct DetectionView {
  double threshold;
  std::vector<DetectionRowView> rows;  // none, static, dynamic, any other, overall last
};
struct RocRowView {
  double criterion_mm, positives, negatives, auc, jMax, threshold, truePositiveRate, specificity,
      falsePositiveMin_mm, falseNegativeMax_mm;
};
struct OverlayRowView {
  std::string estimator;  // ProjectedOT, ProjectedEMT, RedundancyCorrection, VisionCorrection, …
  double samples, min_mm, mean_mm, sd_mm, rms_mm, max_mm;
};
struct OverlayGroupView {
  std::string name;  // Undistorted, Distorted
  std::vector<OverlayRowView> rows;
};
// The tip error of each estimator (issue 14: with a bending calibration), RMS by Distortion.
struct EstimatorRowView {
  std::string distortion;
  double samples, raw_mm, redundancy_mm, model_mm, fused_mm;
  double fusedSamples, rawWhereFused_mm, shown_mm, fusedSigma_mm;  // issue 21; NaN if older
};
struct EstimatorView {
  std::vector<EstimatorRowView> rows;  // none, static, dynamic, any other, overall last
  double jitterRaw_mm, jitterFused_mm, jitterPairs;
  double tipThreshold_mm;
  bool tipSetsTheState = false;  // TipDistrust_mm sets the state (DistrustSource Tip)
  DetectionView tipDetection;    // Table 1 for TipDistrust_mm at its threshold
};
struct SummaryView {
  std::vector<std::string> recordings;
  double samples, unknown, errorLimit_mm;
  double calibratedThreshold;
  std::vector<DetectionView> detection;  // empty without truth; calibrated, then a given one
  std::vector<RocRowView> rocs;          // by criterion
  std::vector<std::pair<std::string, std::vector<RocRowView>>> rocsByDistrust;
  std::vector<OverlayGroupView> overlay;  // empty without an "Overlay"
  std::vector<EstimatorView> estimators;  // empty, or one without a bending calibration

  // Whether the tip's own distrust sets the state, and its ROC rows (empty without them).
  bool TipLeads() const { return !estimators.empty() && estimators.front().tipSetsTheState; }
  const std::vector<RocRowView>* TipRocs() const;
};

// Throws InputError naming the field (e.g. "Detection.Calibrated.none.TruePositive") that is
// not of the type the layout has.
SummaryView ReadSummaryView(const nlohmann::json& summary);

}  // namespace emtrust
