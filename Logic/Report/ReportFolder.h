#pragma once

#include <string>
#include <vector>

#include "Report/DistrustPlot.h"
#include "Report/ResultLog.h"
#include "Report/RunEvaluation.h"

namespace emtrust {

// The report of a bridge run, written into `folder` (created if missing):
//  - overlay-ok.png, overlay-distorted.png, overlay-corrected.png, overlay-unknown.png: the
//    snapshots the log kept (a state that never settled has none);
//  - distrust.png: WriteDistrustPlot; with truth, roc.png: the ROC curves of the distrust for
//    tip errors of at least 2.5, 5, 7.5 and 10 mm (WriteRocPlot);
//  - results.csv: one line per status, with the true errors when known;
//  - summary.md: the state counts and, with truth, Feuerstein et al. 2008's Table 1 per kind of
//    distortion, Table 2 (the ROC key figures, with the sentence a threshold is chosen by) and
//    the vision-based correction's errors; summary.json: the same numbers;
//  - report.html, the front page (HtmlReport): the tables beside the paper's, the plots and
//    snapshots embedded; `source` (e.g. the bridge's address) goes in its header.
// Returns the summary's text. Throws std::runtime_error naming the file that cannot be written.
std::string WriteReportFolder(const std::string& folder, const ResultLog& log,
                              const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                              const std::string& source = "");

}  // namespace emtrust
