#pragma once

#include <string>
#include <vector>

#include "Core/Tracking/Roc.h"

namespace emtrust {

// Writes a PNG of the ROC curves, one per criterion (the paper's Figure 6): true positive rate
// over false positive rate, the chance diagonal, each curve's J_max marked with its threshold,
// a legend with the criterion and AUC. A criterion with one class only is listed as such.
// Throws std::runtime_error naming `path` when it cannot be written.
void WriteRocPlot(const std::vector<RocSummary>& rocs, const std::string& path);

// One such plot per distrust, side by side, each titled with its distrust.
struct RocPanel {
  std::string title;
  std::vector<RocSummary> rocs;
};
void WriteRocPanels(const std::vector<RocPanel>& panels, const std::string& path);

}  // namespace emtrust
