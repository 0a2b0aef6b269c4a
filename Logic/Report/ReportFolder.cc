#include "Report/ReportFolder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "Report/DetectionJson.h"
#include "Report/HtmlReport.h"
#include "Report/RocJson.h"
#include "Report/RocPlot.h"
#include "Report/ThresholdSentence.h"

namespace emtrust {
namespace {

constexpr TrustState kStates[] = {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected,
                                  TrustState::kUnknown};

std::string Lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

void WriteSnapshots(const std::filesystem::path& folder, const ResultLog& log) {
  for (const TrustState state : kStates) {
    const std::optional<OverlaySnapshot>& snapshot = log.snapshot(state);
    if (!snapshot) continue;
    const cv::Mat rgb(snapshot->height, snapshot->width, CV_8UC3,
                      const_cast<std::uint8_t*>(snapshot->rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    const std::filesystem::path path = folder / ("overlay-" + Lower(ToString(state)) + ".png");
    if (!cv::imwrite(path.string(), bgr))
      throw std::runtime_error(path.string() + ": cannot write");
  }
}

std::string Cell(double value, const char* format = "%.4f") {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string Csv(const RunEvaluation& evaluation, const ResultLog& log) {
  std::ostringstream csv;
  csv << "Timestamp_s,State,Distrust,DistrustTranslation_mm,DistrustRotation_deg,TipError_mm,"
         "ShownTipError_mm,Reason\n";
  for (std::size_t i = 0; i < evaluation.points.size(); ++i) {
    const StatusPoint& p = evaluation.points[i];
    const TrustStatus& s = log.rows()[i].status;
    std::string reason = s.reason;
    for (char& c : reason) c = c == '"' ? '\'' : c;
    char time[32];
    std::snprintf(time, sizeof time, "%.6f", p.time_s);
    csv << time << ',' << ToString(p.state) << ',' << Cell(p.distrust) << ','
        << Cell(s.translation_mm) << ',' << Cell(s.rotation_deg) << ',' << Cell(p.tipError_mm)
        << ',' << Cell(p.shownError_mm) << ",\"" << reason << "\"\n";
  }
  return csv.str();
}

std::string Percent(long count, const DetectionCounts& counts) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * counts.Share(count));
  return text;
}

std::string Millimetres(const ErrorStatistics& error) {
  if (error.count == 0) return "–";
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", error.rms());
  return text;
}

std::string TableRow(const DetectionRow& row) {
  const DetectionCounts& c = row.counts;
  return "| " + row.distortion + " | " + std::to_string(c.total()) + " | " +
         Percent(c.truePositive, c) + " | " + Percent(c.falsePositive, c) + " | " +
         Percent(c.trueNegative, c) + " | " + Percent(c.falseNegative, c) + " | " +
         Millimetres(row.error) + " | " + Millimetres(row.correctedError) + " |\n";
}

// Table 2 in the paper's layout, with a sentence a user can choose a threshold from.
std::string RocTable(const std::vector<RocSummary>& rocs) {
  std::ostringstream md;
  md << "\nReceiver operating characteristics of the distrust δ for tip errors of at least each "
        "criterion (Feuerstein et al. 2008, Table 2; `roc.png`):\n\n"
     << "| criterion (mm) | samples above | AUC | J max | threshold | TPR | SPC | FP min (mm) | "
        "FN max (mm) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const RocSummary& r : rocs) {
    md << "| " << Cell(r.criterion_mm, "%g") << " | " << r.positives << " of "
       << r.positives + r.negatives << " | " << Cell(r.auc, "%.2f") << " | " << Cell(r.jMax, "%.2f")
       << " | " << Cell(r.threshold, "%.2f") << " | " << Cell(r.truePositiveRate, "%.2f") << " | "
       << Cell(r.specificity, "%.2f") << " | " << Cell(r.falsePositiveMin_mm, "%.2f") << " | "
       << Cell(r.falseNegativeMax_mm, "%.2f") << " |\n";
  }
  for (const RocSummary& r : rocs) {
    if (r.criterion_mm != 5.0 || r.curve.empty()) continue;
    md << "\n"
       << ThresholdSentence(r.threshold, r.truePositiveRate, 1.0 - r.specificity, r.criterion_mm)
       << "\n";
  }
  return md.str();
}

std::vector<RocSummary> TipRocs(const RunEvaluation& evaluation) {
  return ComputeRocs(evaluation.scoredByTip,
                     {kPaperRocCriteria_mm.begin(), kPaperRocCriteria_mm.end()});
}

nlohmann::json EstimatorsJson(const RunEvaluation& evaluation) {
  return {{"ErrorRms_mm", evaluation.estimators.ToJson()}};
}

// With a bending calibration: every estimate's tip RMS, and the ROC of the tip's distrust.
std::string EstimatorSummary(const RunEvaluation& evaluation) {
  std::ostringstream md;
  md << "\nEvery estimate of the tip, RMS in mm against the truth (raw EM, redundancy-corrected, "
        "the bending model's nearest reachable pose, fused, the tip shown, the raw tip where a "
        "fused one is given), and the RMS of the fused tip's stated σ:\n\n"
     << "| distortion | samples | raw | redundancy | model | fused | shown | raw where fused | "
        "fused σ |\n|---|---|---|---|---|---|---|---|---|\n";
  std::vector<EstimatorTable::Row> rows = evaluation.estimators.rows();
  rows.push_back(evaluation.estimators.Overall());
  for (const EstimatorTable::Row& row : rows) {
    md << "| " << row.distortion << " | " << row.errors[EstimatorTable::kRaw].count;
    for (int i = 0; i < EstimatorTable::kEstimates; ++i) md << " | " << Millimetres(row.errors[i]);
    md << " |\n";
  }
  md << "\nAUC of the tip's own distrust (TipDistrust_mm) for tip errors of at least";
  for (const RocSummary& r : TipRocs(evaluation)) {
    md << ' ' << Cell(r.criterion_mm, "%g") << " mm: " << Cell(r.auc, "%.3f") << ';';
  }
  md << " (`summary.json` TipDistrustROC).\n";
  return md.str();
}

std::string Summary(const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                    const std::vector<RocSummary>& rocs) {
  std::ostringstream md;
  md << "# EMTrust run report\n\nStatus messages by state:";
  for (const TrustState state : kStates) {
    md << ' ' << ToString(state) << ' ' << evaluation.statusCounts[int(state)] << ';';
  }
  md << " distrust threshold " << Cell(limits.threshold) << ".\n";
  if (evaluation.table.rows().empty()) {
    md << "\nNo ground truth: no detection table.\n";
    return md.str();
  }
  md << "\nEM samples against a true tip error above " << Cell(limits.errorLimit_mm)
     << " mm (Feuerstein et al. 2008, Table 1); positive = flagged (DISTORTED, or CORRECTED by "
        "the fused tip). Tip RMS in mm: raw, and as shown (redundancy-corrected when DISTORTED, "
        "the fused tip when CORRECTED).\n\n"
     << "| distortion | samples | true positive | false positive | true negative | false "
        "negative | tip RMS raw | tip RMS shown |\n|---|---|---|---|---|---|---|---|\n";
  for (const DetectionRow& row : evaluation.table.rows()) md << TableRow(row);
  md << TableRow(evaluation.table.Overall());
  md << "\nVision-based correction: " << evaluation.visionAfter.count
     << " frames corrected; tip RMS " << Millimetres(evaluation.visionBefore) << " mm before, "
     << Millimetres(evaluation.visionAfter) << " mm after.\n";
  if (evaluation.samplesWithoutTruth > 0) {
    md << "\n" << evaluation.samplesWithoutTruth << " samples had no truth (left out).\n";
  }
  md << RocTable(rocs);
  if (!evaluation.estimators.empty()) md << EstimatorSummary(evaluation);
  return md.str();
}

nlohmann::json Json(const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                    const std::vector<RocSummary>& rocs) {
  nlohmann::json json;
  json["Threshold"] = limits.threshold;
  json["ErrorLimit_mm"] = limits.errorLimit_mm;
  for (const TrustState state : kStates)
    json["States"][ToString(state)] = evaluation.statusCounts[int(state)];
  std::vector<DetectionRow> rows = evaluation.table.rows();
  if (!rows.empty()) rows.push_back(evaluation.table.Overall());
  for (const DetectionRow& row : rows) {
    const DetectionCounts& c = row.counts;
    json["Table"].push_back({{"Distortion", row.distortion},
                             {"Samples", c.total()},
                             {"TruePositive", c.Share(c.truePositive)},
                             {"FalsePositive", c.Share(c.falsePositive)},
                             {"TrueNegative", c.Share(c.trueNegative)},
                             {"FalseNegative", c.Share(c.falseNegative)},
                             {"TipRmsRaw_mm", row.error.rms()},
                             {"TipRmsShown_mm", row.correctedError.rms()}});
  }
  if (!rows.empty()) json["ROC"] = RocJson(rocs);
  if (!evaluation.estimators.empty()) {
    json["Estimators"] = EstimatorsJson(evaluation);
    json["TipDistrustROC"] = RocJson(TipRocs(evaluation));
  }
  json["VisionCorrectedFrames"] = evaluation.visionAfter.count;
  if (evaluation.visionAfter.count > 0) {
    json["VisionTipRmsBefore_mm"] = evaluation.visionBefore.rms();
    json["VisionTipRmsAfter_mm"] = evaluation.visionAfter.rms();
  }
  return json;
}

// The run's numbers in the layout of `emtrust evaluate`'s summary.json, for the page.
nlohmann::json PageSummary(const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                           const std::vector<RocSummary>& rocs) {
  nlohmann::json summary;
  summary["DistrustThreshold"] = limits.threshold;
  if (evaluation.table.rows().empty()) return summary;
  summary["Samples"] = evaluation.table.Overall().counts.total();
  // Where the tip's own distrust sets the state, the states' table is its Table 1, and δ's is
  // the same samples flagged by δ.
  const bool tipLeads = std::isfinite(limits.tipThreshold_mm) && !evaluation.estimators.empty() &&
                        !evaluation.deltaTable.rows().empty();
  summary["Detection"] = {
      {"ErrorLimit_mm", limits.errorLimit_mm},
      {"Unknown", evaluation.statusCounts[int(TrustState::kUnknown)]},
      {"Calibrated", DetectionJson(tipLeads ? evaluation.deltaTable : evaluation.table)}};
  if (tipLeads) {
    summary["TipDetection"] = {{"Threshold_mm", limits.tipThreshold_mm},
                               {"SetsTheState", true},
                               {"Table", DetectionJson(evaluation.table)}};
  }
  summary["ROC"] = RocJson(rocs);
  if (!evaluation.estimators.empty()) {
    summary["Estimators"] = EstimatorsJson(evaluation);
    summary["ROCByDistrust"] = {{"Distrust", RocJson(rocs)},
                                {"TipDistrust_mm", RocJson(TipRocs(evaluation))}};
  }
  return summary;
}

void WritePage(const std::filesystem::path& dir, const ResultLog& log,
               const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
               const std::vector<RocSummary>& rocs, const std::string& source) {
  HtmlReportInput page;
  page.title = "EMTrust run report";
  page.date = CurrentUtcTime();
  page.summary = PageSummary(evaluation, limits, rocs);
  if (!source.empty()) page.facts.emplace_back("Source", source);
  std::string states;
  for (const TrustState state : kStates) {
    states += (states.empty() ? "" : ", ") + std::string(ToString(state)) + " " +
              std::to_string(evaluation.statusCounts[int(state)]);
  }
  page.facts.emplace_back("Status messages", states);
  if (evaluation.visionAfter.count > 0) {
    page.facts.emplace_back("Vision-based correction",
                            std::to_string(evaluation.visionAfter.count) + " frames; tip RMS " +
                                Millimetres(evaluation.visionBefore) + " mm before, " +
                                Millimetres(evaluation.visionAfter) + " mm after");
  }
  const std::string lead =
      limits.tipThreshold_mm > 0.0
          ? "The tip's own distrust, which sets the state, with its threshold, and δ in grey, "
            "scaled so that its threshold falls on the same line; "
          : "Distrust with its threshold; ";
  page.figures.push_back({"Distrust over time", (dir / "distrust.png").string(),
                          lead + "the true tip error with the error limit when the truth is "
                                 "known, and the state of each status under the plot.",
                          FigurePlace::kDetection});
  if (!evaluation.table.rows().empty()) {
    page.figures.push_back({"ROC curves of the distrust (the paper's Figure 6)",
                            (dir / "roc.png").string(),
                            "True over false positive rate for each criterion; J_max marked "
                            "with its threshold.",
                            FigurePlace::kRoc});
  }
  for (const TrustState state : kStates) {
    if (!log.snapshot(state)) continue;
    const std::string name = "overlay-" + Lower(ToString(state)) + ".png";
    page.figures.push_back({"Overlay, " + std::string(ToString(state)), (dir / name).string(),
                            "The last laparoscope overlay `emtrust run` published in this state.",
                            FigurePlace::kEnd});
  }
  page.overlayAbsentReason =
      "A live run has no optical tip body to measure overlay errors against: `emtrust evaluate` "
      "gives Table 3 for a recording with video and ground truth.";
  WriteHtmlReport((dir / "report.html").string(), page);
}

}  // namespace

std::string WriteReportFolder(const std::string& folder, const ResultLog& log,
                              const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                              const std::string& source) {
  const std::filesystem::path dir(folder);
  std::filesystem::create_directories(dir);
  WriteSnapshots(dir, log);
  const std::vector<RocSummary> rocs =
      ComputeRocs(evaluation.scored, {kPaperRocCriteria_mm.begin(), kPaperRocCriteria_mm.end()});
  WriteDistrustPlot(evaluation, limits, (dir / "distrust.png").string());
  if (!evaluation.table.rows().empty()) {
    WriteRocPlot(rocs, (dir / "roc.png").string());
  }
  WriteText(dir / "results.csv", Csv(evaluation, log));
  const std::string summary = Summary(evaluation, limits, rocs);
  WriteText(dir / "summary.md", summary);
  WriteText(dir / "summary.json", Json(evaluation, limits, rocs).dump(2) + "\n");
  WritePage(dir, log, evaluation, limits, rocs, source);
  return summary;
}

}  // namespace emtrust
