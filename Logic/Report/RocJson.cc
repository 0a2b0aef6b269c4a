#include "Report/RocJson.h"

#include <cstdio>

namespace emtrust {

nlohmann::json RocJson(const std::vector<RocSummary>& rocs) {
  nlohmann::json json = nlohmann::json::object();
  for (const RocSummary& r : rocs) {
    char key[32];
    std::snprintf(key, sizeof key, "%g", r.criterion_mm);
    json[key] = {{"Positives", r.positives},
                 {"Negatives", r.negatives},
                 {"AUC", r.auc},
                 {"Jmax", r.jMax},
                 {"Threshold", r.threshold},
                 {"TPR", r.truePositiveRate},
                 {"SPC", r.specificity},
                 {"FPmin", r.falsePositiveMin_mm},
                 {"FNmax", r.falseNegativeMax_mm}};
  }
  return json;
}

}  // namespace emtrust
