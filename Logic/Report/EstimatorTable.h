#pragma once

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"

namespace emtrust {

// The tip's position error of every estimate per EM sample (issues 14 and 21) — raw,
// redundancy-corrected, the bending model's nearest reachable pose, the fused tip where some
// estimate fits the model, and the tip shown (the fused one where CORRECTED by it, else the raw
// one) — by Distortion, in order of first appearance, for detect, evaluate and report alike.
// Each estimate counts the samples it has; the raw tip's error over the samples with a fused tip
// is kept too, so that the two are compared on the same samples, and the RMS of the fused tip's
// stated 1-σ (TipFusedSigma_mm), so that what it claims is set beside what it achieves.
struct TipErrors {
  double raw_mm = 0.0;
  double redundancy_mm = 0.0;
  double model_mm = std::numeric_limits<double>::quiet_NaN();
  double fused_mm = std::numeric_limits<double>::quiet_NaN();  // NaN: no fused tip
  double shown_mm = std::numeric_limits<double>::quiet_NaN();
  double fusedSigma_mm = std::numeric_limits<double>::quiet_NaN();  // the fused tip's stated σ
};

class EstimatorTable {
 public:
  enum Estimate {
    kRaw,
    kRedundancy,
    kModel,
    kFused,
    kShown,
    kRawWhereFused,
    kFusedSigma,  // not an error: the RMS of the fused tips' σ
    kEstimates
  };
  struct Row {
    std::string distortion;
    std::array<ErrorStatistics, kEstimates> errors;
  };

  void Add(const std::string& distortion, const TipErrors& errors);
  bool empty() const { return rows_.empty(); }
  const std::vector<Row>& rows() const { return rows_; }
  Row Overall() const;  // all rows pooled, named "overall"

  // {"none": {"Samples": n, "TipToTracker": rms, "TipRedundToTracker": rms,
  //  "TipModelToTracker": rms, "TipFusedToTracker": rms, "TipShown": rms,
  //  "TipToTrackerWhereFused": rms, "TipFusedSigma": rms, "FusedSamples": n}, ...,
  //  "overall": {...}} (mm).
  nlohmann::json ToJson() const;
  // The same as CSV (Distortion, Samples, FusedSamples, then each RMS), the overall row last.
  void WriteCsv(const std::string& path) const;

  // "TipToTracker", ..., "TipShown", "TipToTrackerWhereFused", "TipFusedSigma".
  static const char* NameOf(Estimate estimate);

 private:
  std::vector<Row> rows_;
};

}  // namespace emtrust
