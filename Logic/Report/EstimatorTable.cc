#include "Report/EstimatorTable.h"

#include <algorithm>
#include <fstream>

#include "Core/Geometry/InputError.h"

namespace emtrust {

const char* EstimatorTable::NameOf(Estimate estimate) {
  constexpr const char* kNames[] = {"TipToTracker", "TipRedundToTracker", "TipModelToTracker",
                                    "TipFusedToTracker"};
  return kNames[estimate];
}

void EstimatorTable::Add(const std::string& distortion, double raw_mm, double redundancy_mm,
                         double model_mm, double fused_mm) {
  auto row = std::find_if(rows_.begin(), rows_.end(),
                          [&](const Row& r) { return r.distortion == distortion; });
  if (row == rows_.end()) row = rows_.insert(rows_.end(), Row{distortion, {}});
  const double errors[] = {raw_mm, redundancy_mm, model_mm, fused_mm};
  for (int i = 0; i < kEstimates; ++i) row->errors[i].Add(errors[i]);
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
    for (int i = 0; i < kEstimates; ++i) entry[NameOf(Estimate(i))] = row.errors[i].rms();
  }
  return json;
}

void EstimatorTable::WriteCsv(const std::string& path) const {
  std::ofstream csv(path);
  csv << "Distortion,Samples";
  for (int i = 0; i < kEstimates; ++i) csv << ',' << NameOf(Estimate(i)) << "_RMS_mm";
  csv << '\n';
  std::vector<Row> rows = rows_;
  rows.push_back(Overall());
  for (const Row& row : rows) {
    csv << row.distortion << ',' << row.errors[kRaw].count;
    for (int i = 0; i < kEstimates; ++i) csv << ',' << row.errors[i].rms();
    csv << '\n';
  }
  if (!csv.flush()) throw InputError(path, "", "a file that can be written", "");
}

}  // namespace emtrust
