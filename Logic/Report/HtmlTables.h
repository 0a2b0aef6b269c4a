#pragma once

#include <string>

#include "Report/SummaryView.h"

namespace emtrust::html {

// The report page's tables, each of the evaluation's beside the paper's own
// (Logic/Report/PaperTables.h); HTML fragments, empty where the summary has no such part.
std::string DetectionTables(const SummaryView& summary);     // Table 1, per threshold
std::string RocTables(const SummaryView& summary);           // Table 2
std::string DistrustComparison(const SummaryView& summary);  // AUC, J_max per distrust
std::string OverlayTables(const SummaryView& summary);       // Table 3
std::string EstimatorTables(const SummaryView& summary);     // issue 14: every tip estimate

}  // namespace emtrust::html
