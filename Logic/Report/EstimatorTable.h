#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"

namespace emtrust {

// The tip's position error of every estimate per EM sample (issue 14) — raw, redundancy-
// corrected, the bending model's nearest reachable pose and the fused tip — by Distortion, in
// order of first appearance, for detect, evaluate and report alike.
class EstimatorTable {
 public:
  enum Estimate { kRaw, kRedundancy, kModel, kFused, kEstimates };
  struct Row {
    std::string distortion;
    std::array<ErrorStatistics, kEstimates> errors;
  };

  void Add(const std::string& distortion, double raw_mm, double redundancy_mm, double model_mm,
           double fused_mm);
  bool empty() const { return rows_.empty(); }
  const std::vector<Row>& rows() const { return rows_; }
  Row Overall() const;  // all rows pooled, named "overall"

  // {"none": {"Samples": n, "TipToTracker": rms, "TipRedundToTracker": rms,
  //  "TipModelToTracker": rms, "TipFusedToTracker": rms}, ..., "overall": {...}} (mm).
  nlohmann::json ToJson() const;
  // The same as CSV (Distortion, Samples, then each RMS), the overall row last.
  void WriteCsv(const std::string& path) const;

  static const char* NameOf(Estimate estimate);  // "TipToTracker", ...

 private:
  std::vector<Row> rows_;
};

}  // namespace emtrust
