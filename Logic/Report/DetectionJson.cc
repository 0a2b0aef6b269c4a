#include "Report/DetectionJson.h"

#include <cmath>

namespace emtrust {
namespace {

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

}  // namespace

nlohmann::json DetectionJson(const DetectionTable& table) {
  std::vector<DetectionRow> rows = table.rows();
  rows.push_back(table.Overall());
  nlohmann::json json = nlohmann::json::object();
  for (const DetectionRow& row : rows) {
    const DetectionCounts& c = row.counts;
    json[row.distortion] = {{"Samples", c.total()},
                            {"TruePositive", c.Share(c.truePositive)},
                            {"FalsePositive", c.Share(c.falsePositive)},
                            {"TrueNegative", c.Share(c.trueNegative)},
                            {"FalseNegative", c.Share(c.falseNegative)},
                            {"Correct", c.Share(c.truePositive + c.trueNegative)},
                            {"TipErrorRms_mm", Number(row.error.rms())},
                            {"TipRedundErrorRms_mm", Number(row.correctedError.rms())}};
  }
  return json;
}

}  // namespace emtrust
