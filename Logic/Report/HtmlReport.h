#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace emtrust {

// Where a figure goes on the page: under Table 1, under Table 2, under Table 3, at the end.
enum class FigurePlace { kDetection, kRoc, kOverlay, kEnd };

// A PNG shown in the report, embedded in the page.
struct ReportFigure {
  std::string title;
  std::string pngPath;
  std::string caption;
  FigurePlace place = FigurePlace::kEnd;
};

// What the page is about. `summary` is the layout `emtrust evaluate` writes as summary.json:
// Samples, DistrustThreshold, Recordings (optional), Detection {ErrorLimit_mm, Unknown,
// Calibrated, and optionally Given with GivenThreshold} with DetectionJson's rows, ROC (RocJson),
// and optionally ROCByDistrust {name: ROC} and Overlay {Undistorted, Distorted: {estimator:
// {Samples, Min, Mean, SD, RMS, Max}}} (mm). Detection and ROC may be absent (no ground truth).
struct HtmlReportInput {
  std::string title;  // e.g. "EMTrust evaluation"
  std::string date;   // as printed; CurrentUtcTime() for now
  nlohmann::json summary;
  // Further lines of the header, label and text (e.g. the source of a live run).
  std::vector<std::pair<std::string, std::string>> facts;
  std::vector<ReportFigure> figures;
  // Said instead of Table 3 when the summary has no Overlay; a generic reason when empty.
  std::string overlayAbsentReason;
};

// The report as one self-contained HTML page: inline CSS, every figure a data: URI, no script
// and nothing fetched from elsewhere, so that it opens offline. Sets Tables 1–3 of Feuerstein et
// al. 2008 (Logic/Report/PaperTables.h) beside the evaluation's own, with the sentences a
// threshold is chosen by (ThresholdSentence). Throws std::runtime_error naming a figure that
// cannot be read, InputError naming the summary's field that has the wrong type.
std::string HtmlReport(const HtmlReportInput& input);
// Writes HtmlReport(input) to `path`; throws std::runtime_error naming it when it cannot.
void WriteHtmlReport(const std::string& path, const HtmlReportInput& input);

// "2026-12-18 01:46 UTC".
std::string CurrentUtcTime();

}  // namespace emtrust
