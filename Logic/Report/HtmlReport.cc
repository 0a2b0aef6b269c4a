#include "Report/HtmlReport.h"

#include <cmath>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "Report/Base64.h"
#include "Report/HtmlTables.h"
#include "Report/HtmlText.h"
#include "Report/PaperTables.h"
#include "Report/SummaryView.h"
#include "Report/ThresholdSentence.h"

namespace emtrust {
namespace {

using html::Criterion;
using html::DetectionTables;
using html::DistrustComparison;
using html::Escape;
using html::EstimatorTables;
using html::Fixed;
using html::Integer;
using html::OverlayTables;
using html::Percent;
using html::RocTables;

// Plain and printable: a technical report, not a dashboard. Fonts are the reader's own.
constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", "Segoe UI", Helvetica, Arial, sans-serif; color: #1d232a;
       background: #fff; margin: 24px auto; max-width: 1240px; padding: 0 16px;
       font-size: 14px; line-height: 1.45; }
h1 { font-size: 24px; margin: 0 0 4px; }
h2 { font-size: 18px; margin: 32px 0 8px; padding-bottom: 4px; border-bottom: 2px solid #1d232a; }
h3 { font-size: 14px; margin: 0 0 6px; }
p { margin: 6px 0; }
.subtitle { color: #57606a; margin-bottom: 16px; }
.facts { border-collapse: collapse; margin: 8px 0 0; }
.facts th { text-align: left; font-weight: 600; padding: 2px 16px 2px 0; vertical-align: top; }
.facts td { padding: 2px 0; }
.pair { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start;
        margin-bottom: 16px; }
.block { flex: 0 0 auto; width: min-content; }
.paper { background: #f5f6f7; border-left: 4px solid #8c959f; padding: 8px 10px; }
table.data { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 12.5px; }
table.data th, table.data td { padding: 3px 5px; border-bottom: 1px solid #d0d7de; }
table.data th { background: #eaeef2; font-weight: 600; text-align: center; line-height: 1.25;
                white-space: nowrap; vertical-align: bottom; }
table.data td { text-align: right; white-space: nowrap; }
table.data td.label { text-align: left; }
table.data tr.total td { font-weight: 600; border-top: 1.5px solid #1d232a; }
table.data tr.group td { text-align: left; font-weight: 600; background: #f5f6f7; }
.caption { color: #57606a; font-size: 12.5px; max-width: 600px; margin-top: 6px; }
.advice { background: #eef6ee; border-left: 4px solid #2f7d32; padding: 8px 14px; }
.advice li { margin: 4px 0; }
.note { color: #57606a; font-style: italic; }
figure { margin: 16px 0; }
figure img { max-width: 100%; width: 800px; border: 1px solid #d0d7de; }
.gallery { display: flex; flex-wrap: wrap; gap: 0 16px; }
.gallery figure { width: 560px; }
figcaption { color: #57606a; font-size: 12.5px; margin-top: 4px; }
footer { margin-top: 40px; color: #57606a; font-size: 12px; border-top: 1px solid #d0d7de;
         padding-top: 8px; }
)";

std::string Figure(const ReportFigure& figure) {
  std::ifstream in(figure.pngPath, std::ios::binary);
  if (!in) throw std::runtime_error(figure.pngPath + ": cannot read (a figure of the report)");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.size() < 8 || bytes.compare(1, 3, "PNG") != 0) {
    throw std::runtime_error(figure.pngPath + ": not a PNG image (a figure of the report)");
  }
  return "<figure><h3>" + Escape(figure.title) + "</h3><img alt=\"" + Escape(figure.title) +
         "\" src=\"data:image/png;base64," + Base64(bytes) + "\"><figcaption>" +
         Escape(figure.caption) + "</figcaption></figure>\n";
}

std::string Figures(const HtmlReportInput& input, FigurePlace place) {
  std::string html;
  for (const ReportFigure& figure : input.figures) {
    if (figure.place == place) html += Figure(figure);
  }
  return html;
}

std::string Header(const HtmlReportInput& input, const SummaryView& s) {
  std::string html = "<h1>" + Escape(input.title) +
                     "</h1>\n<div class=\"subtitle\">Error detection of the EM-tracked "
                     "laparoscopic ultrasound tip, judged as in " +
                     kPaperReference + "</div>\n<table class=\"facts\">\n";
  const auto fact = [&html](const std::string& label, const std::string& text) {
    html += "<tr><th>" + Escape(label) + "</th><td>" + text + "</td></tr>\n";
  };
  std::string recordings;
  for (const std::string& r : s.recordings) {
    recordings += (recordings.empty() ? "" : "<br>") + Escape(r);
  }
  if (!recordings.empty()) fact(s.recordings.size() == 1 ? "Recording" : "Recordings", recordings);
  for (const auto& [label, text] : input.facts) fact(label, Escape(text));
  if (std::isfinite(s.samples)) {
    fact("EM samples", Integer(s.samples) + " with ground truth" +
                           (s.unknown > 0 ? "; " + Integer(s.unknown) + " UNKNOWN left out" : ""));
  }
  std::string thresholds = "δ = " + Fixed(s.calibratedThreshold) + " (calibrated)";
  if (s.detection.size() > 1) thresholds += ", δ = " + Fixed(s.detection[1].threshold) + " (given)";
  if (s.TipLeads()) {
    fact("State set by", "the tip's own distrust, threshold " +
                             Fixed(s.estimators.front().tipThreshold_mm) +
                             " mm (bending calibration)");
  }
  fact(s.TipLeads() ? "Shaft distrust threshold" : "Distrust threshold", thresholds);
  if (std::isfinite(s.errorLimit_mm)) fact("Error limit", Fixed(s.errorLimit_mm) + " mm (Table 1)");
  fact("Written", Escape(input.date));
  return html + "</table>\n";
}

std::string DetectionAdvice(const DetectionView& table, double errorLimit_mm, const char* which,
                            bool tipDistrust = false) {
  if (table.rows.empty() || table.rows.back().distortion != "overall") return "";
  const DetectionRowView& all = table.rows.back();
  const std::string sentence = ThresholdSentence(
      table.threshold, all.truePositive / (all.truePositive + all.falseNegative),
      all.falsePositive / (all.falsePositive + all.trueNegative), errorLimit_mm, tipDistrust);
  if (sentence.empty()) return "";
  const PaperDetectionRow& paper = kPaperTable1.back();  // its average
  return "<li>" + Escape(sentence) + " That is the " + which + " threshold; it classifies " +
         Percent(all.correct) + " of the samples correctly (the paper: " +
         Percent((paper.truePositive_percent + paper.trueNegative_percent) / 100) +
         " at δ = " + Fixed(kPaperDetectionThreshold, 0) + ").</li>\n";
}

std::string RocAdvice(const RocRowView& r, bool tipDistrust = false) {
  const std::string sentence = ThresholdSentence(r.threshold, r.truePositiveRate,
                                                 1.0 - r.specificity, r.criterion_mm, tipDistrust);
  if (sentence.empty()) {
    return "<li>For tip errors over " + Criterion(r.criterion_mm) +
           " mm there is nothing to choose: all samples are on one side (" + Integer(r.positives) +
           " at or above, " + Integer(r.negatives) + " below).</li>\n";
  }
  // Below this many erroneous samples a rate moves by several percent with each one.
  constexpr double kFewPositives = 30;
  const std::string few = r.positives < kFewPositives
                              ? " Only " + Integer(r.positives) + " samples reach " +
                                    Criterion(r.criterion_mm) + " mm: a rough figure."
                              : "";
  return "<li>" + Escape(sentence) + " That is the best trade-off for " +
         Criterion(r.criterion_mm) + " mm (J<sub>max</sub> = " + Fixed(r.jMax) + ")." + few +
         "</li>\n";
}

// Where the tip's own distrust sets the state, its sentences come first, then δ's.
std::string Advice(const SummaryView& s) {
  std::string items;
  const std::vector<RocRowView>* tipRocs = s.TipRocs();
  if (s.TipLeads()) {
    items += DetectionAdvice(s.estimators.front().tipDetection, s.errorLimit_mm,
                             "calibrated (it sets the state)", true);
    if (tipRocs != nullptr)
      for (const RocRowView& r : *tipRocs) items += RocAdvice(r, true);
  }
  const char* which[] = {"calibrated", "given"};
  for (std::size_t k = 0; k < s.detection.size() && k < 2; ++k) {
    items += DetectionAdvice(s.detection[k], s.errorLimit_mm, which[k]);
  }
  for (const RocRowView& r : s.rocs) items += RocAdvice(r);
  if (items.empty()) return "";
  return "<h2>Choosing a threshold</h2>\n<div class=\"advice\"><ul>\n" + items +
         "</ul><p class=\"caption\">A lower threshold catches more errors and raises more false "
         "alarms; J<sub>max</sub> (Youden's index, TPR + SPC − 1, eq. 12) marks where the two are "
         "best balanced. The thresholds are the calibration file's: DistrustThreshold for δ, "
         "EMTrustBending TipDistrustThresholdMm for the tip's own distrust.</p></div>\n";
}

std::string Section(const std::string& heading, const std::string& body,
                    const std::string& absent) {
  return "<h2>" + heading + "</h2>\n" +
         (body.empty() ? "<p class=\"note\">" + Escape(absent) + "</p>\n" : body);
}

std::string Body(const HtmlReportInput& input, const SummaryView& s) {
  const std::string noTruth = "No ground truth: the samples cannot be judged, so there is no ";
  std::string html =
      Header(input, s) + Advice(s) +
      Section("Table 1 — Detection", DetectionTables(s), noTruth + "detection table.") +
      Figures(input, FigurePlace::kDetection) +
      Section("Table 2 — Receiver operating characteristics", RocTables(s) + DistrustComparison(s),
              noTruth + "ROC.") +
      Figures(input, FigurePlace::kRoc);
  const std::string overlayAbsent =
      input.overlayAbsentReason.empty()
          ? "Not in this evaluation: overlay errors need a tracked laparoscope video of the "
            "tip body's reference marker and its optical ground truth."
          : input.overlayAbsentReason;
  html += Section("Table 3 — Overlay errors", OverlayTables(s), overlayAbsent) +
          Figures(input, FigurePlace::kOverlay);
  if (!s.estimators.empty()) {
    html += Section("Beyond the paper — the bending model's estimates", EstimatorTables(s), "");
  }
  const std::string more = Figures(input, FigurePlace::kEnd);
  return more.empty() ? html
                      : html + "<h2>Figures</h2>\n<div class=\"gallery\">" + more + "</div>\n";
}

}  // namespace

std::string HtmlReport(const HtmlReportInput& input) {
  const SummaryView s = ReadSummaryView(input.summary);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << Escape(input.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
       << Body(input, s)
       << "<footer>Written by EMTrust. The paper's figures: M. Feuerstein, T. Reichl, J. Vogel, "
          "J. Traub, N. Navab, \"New Approaches to Online Estimation of Electromagnetic "
          "Tracking Errors for Laparoscopic Ultrasonography\", Computer Aided Surgery, 2008, "
          "Tables 1–3.</footer>\n"
       << "</body>\n</html>\n";
  return html.str();
}

void WriteHtmlReport(const std::string& path, const HtmlReportInput& input) {
  const std::string html = HtmlReport(input);
  std::ofstream out(path, std::ios::binary);
  out << html;
  if (!out.flush()) throw std::runtime_error(path + ": cannot write");
}

std::string CurrentUtcTime() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

}  // namespace emtrust
