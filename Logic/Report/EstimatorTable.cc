#include "Report/EstimatorTable.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "Core/Geometry/InputError.h"

namespace emtrust {

const char* EstimatorTable::NameOf(Estimate estimate) {
  constexpr const char* kNames[] = {
      "TipToTracker", "TipRedundToTracker",     "TipModelToTracker", "TipFusedToTracker",
      "TipShown",     "TipToTrackerWhereFused", "TipFusedSigma"};
  return kNames[estimate];
}

void EstimatorTable::Add(const std::string& distortion, const TipErrors& e) {
  auto row = std::find_if(rows_.begin(), rows_.end(),
                          [&](const Row& r) { return r.distortion == distortion; });
  if (row == rows_.end()) row = rows_.insert(rows_.end(), Row{distortion, {}});
  const bool fused = std::isfinite(e.fused_mm);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double errors[] = {e.raw_mm,
                           e.redundancy_mm,
                           e.model_mm,
                           e.fused_mm,
                           e.shown_mm,
                           fused ? e.raw_mm : nan,
                           fused ? e.fusedSigma_mm : nan};
  for (int i = 0; i < kEstimates; ++i)
    if (std::isfinite(errors[i])) row->errors[i].Add(errors[i]);
}

EstimatorTable::Row EstimatorTable::Overall() const {
  Row overall{"overall", {}};
  for (const Row& row : rows_) {
    for (int i = 0; i < kEstimates; ++i) overall.errors[i] += row.errors[i];
  }
  return overall;
}

nlohmann::json EstimatorTable::ToJson() const {
  nlohmann::json json = nlohmann::json::object();
  std::vector<Row> rows = rows_;
  rows.push_back(Overall());
  for (const Row& row : rows) {
    nlohmann::json& entry = json[row.distortion];
    entry["Samples"] = row.errors[kRaw].count;
    entry["FusedSamples"] = row.errors[kFused].count;
    for (int i = 0; i < kEstimates; ++i) entry[NameOf(Estimate(i))] = row.errors[i].rms();
  }
  return json;
}

void EstimatorTable::WriteCsv(const std::string& path) const {
  std::ofstream csv(path);
  csv << "Distortion,Samples,FusedSamples";
  for (int i = 0; i < kEstimates; ++i) csv << ',' << NameOf(Estimate(i)) << "_RMS_mm";
  csv << '\n';
  std::vector<Row> rows = rows_;
  rows.push_back(Overall());
  for (const Row& row : rows) {
    csv << row.distortion << ',' << row.errors[kRaw].count << ',' << row.errors[kFused].count;
    for (int i = 0; i < kEstimates; ++i) csv << ',' << row.errors[i].rms();
    csv << '\n';
  }
  if (!csv.flush()) throw InputError(path, "", "a file that can be written", "");
}

}  // namespace emtrust
