#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "Core/Tracking/Roc.h"

namespace emtrust {

// Table 2 as `emtrust evaluate --json` and the report's summary.json give it: one object per
// criterion, keyed by the criterion in mm ("2.5", "5", ...), with Positives, Negatives, AUC,
// Jmax, Threshold, TPR, SPC, FPmin, FNmax (null where undefined).
nlohmann::json RocJson(const std::vector<RocSummary>& rocs);

}  // namespace emtrust
