// emtrust evaluate RECORDING... --calibration CALIB.xml --output DIR [--error-limit MM]
//                  [--criteria 2.5,5,7.5,10] [--threshold X] [--ground-truth auto] [--json]
// The paper's detection table (Table 1) and receiver operating characteristics (Table 2,
// Figure 6) for recordings with ground truth, each evaluated as `emtrust detect` does and all
// pooled.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "CsvWriter.h"
#include "EvaluateOverlay.h"
#include "EvaluateRecordings.h"
#include "IO/Config/CalibrationFile.h"
#include "RecordingInput.h"
#include "Report/DetectionJson.h"
#include "Report/EstimatorTable.h"
#include "Report/HtmlReport.h"
#include "Report/RecordingEvaluation.h"
#include "Report/RocJson.h"
#include "Report/RocPlot.h"

namespace emtrust::cli {
namespace {

struct EvaluateArguments {
  std::vector<std::string> recordings;
  std::string calibration;
  std::string output;
  double errorLimit_mm = 2.0;
  std::vector<double> criteria_mm{kPaperRocCriteria_mm.begin(), kPaperRocCriteria_mm.end()};
  std::optional<double> threshold;
  std::string groundTruth = "auto";
  bool noVideo = false;
  bool json = false;
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
};

void AddDetectionRows(CsvWriter& csv, const char* at, double threshold,
                      const DetectionTable& table) {
  std::vector<DetectionRow> rows = table.rows();
  rows.push_back(table.Overall());
  for (const DetectionRow& row : rows) {
    const DetectionCounts& c = row.counts;
    csv.Text(at).Number(threshold).Text(row.distortion).Number(double(c.total()));
    for (const long n : {c.truePositive, c.falsePositive, c.trueNegative, c.falseNegative}) {
      csv.Number(c.Share(n));
    }
    csv.Number(c.Share(c.truePositive + c.trueNegative))
        .Number(row.error.rms())
        .Number(row.correctedError.rms());
    csv.EndRow();
  }
}

nlohmann::json WriteDetection(const EvaluateArguments& arguments, const EvaluationPool& pool,
                              double calibrated, const std::filesystem::path& folder) {
  CsvWriter csv(
      (folder / "detection.csv").string(),
      {"At", "Threshold", "Distortion", "Samples", "TruePositive", "FalsePositive", "TrueNegative",
       "FalseNegative", "Correct", "TipErrorRms_mm", "TipRedundErrorRms_mm"});
  nlohmann::json json;
  json["ErrorLimit_mm"] = arguments.errorLimit_mm;
  json["Unknown"] = pool.unknown();
  const DetectionTable atCalibrated =
      DetectionAt(pool.samples(), calibrated, arguments.errorLimit_mm);
  AddDetectionRows(csv, "calibrated", calibrated, atCalibrated);
  json["Calibrated"] = DetectionJson(atCalibrated);
  if (arguments.threshold) {
    const DetectionTable atGiven =
        DetectionAt(pool.samples(), *arguments.threshold, arguments.errorLimit_mm);
    AddDetectionRows(csv, "given", *arguments.threshold, atGiven);
    json["GivenThreshold"] = *arguments.threshold;
    json["Given"] = DetectionJson(atGiven);
  }
  csv.Close();
  return json;
}

nlohmann::json WriteRoc(const std::vector<RocSummary>& rocs, const std::filesystem::path& folder) {
  CsvWriter table((folder / "roc.csv").string(),
                  {"Criterion_mm", "Positives", "Negatives", "AUC", "Jmax", "Threshold", "TPR",
                   "SPC", "FPmin_mm", "FNmax_mm"});
  CsvWriter curves((folder / "roc-curves.csv").string(),
                   {"Criterion_mm", "Threshold", "TPR", "FPR"});
  for (const RocSummary& r : rocs) {
    table.Number(r.criterion_mm).Number(double(r.positives)).Number(double(r.negatives));
    table.Number(r.auc).Number(r.jMax).Number(r.threshold).Number(r.truePositiveRate);
    table.Number(r.specificity).Number(r.falsePositiveMin_mm).Number(r.falseNegativeMax_mm);
    table.EndRow();
    for (const RocPoint& p : r.curve) {
      curves.Number(r.criterion_mm).Number(p.threshold).Number(p.truePositiveRate);
      curves.Number(p.falsePositiveRate).EndRow();
    }
  }
  table.Close();
  curves.Close();
  WriteRocPlot(rocs, (folder / "roc.png").string());
  return RocJson(rocs);
}

// DIR/report.html: the summary with its plots, in one page. Returns its path.
std::string WritePage(const nlohmann::json& summary, const std::string& overlayAbsent,
                      const std::filesystem::path& folder) {
  HtmlReportInput page;
  page.title = "EMTrust evaluation";
  page.date = CurrentUtcTime();
  page.summary = summary;
  page.overlayAbsentReason = overlayAbsent;
  page.figures.push_back({"ROC curves of the distrust (the paper's Figure 6)",
                          (folder / "roc.png").string(),
                          "True over false positive rate for each criterion; J_max marked with its "
                          "threshold. A curve higher and further left detects better.",
                          FigurePlace::kRoc});
  page.figures.push_back({"ROC curves of each distrust, side by side",
                          (folder / "roc-distrusts.png").string(),
                          "The same curves for δ and for each of its two parts alone: the distrust "
                          "whose curves lie higher detects the tip's errors better.",
                          FigurePlace::kRoc});
  const std::string path = (folder / "report.html").string();
  WriteHtmlReport(path, page);
  return path;
}

// Table 2 on standard error, in the paper's layout.
void PrintRoc(const std::vector<RocSummary>& rocs) {
  std::fprintf(stderr,
               "emtrust evaluate: ROC key figures (layout of Feuerstein 2008, Table 2)\n"
               "  %-9s %5s %5s %9s %5s %5s %7s %7s %6s %6s\n",
               "criterion", "AUC", "Jmax", "threshold", "TPR", "SPC", "FPmin", "FNmax", "pos",
               "neg");
  for (const RocSummary& r : rocs) {
    std::fprintf(stderr, "  %6.1f mm %5.2f %5.2f %9.2f %5.2f %5.2f %7.2f %7.2f %6zu %6zu\n",
                 r.criterion_mm, r.auc, r.jMax, r.threshold, r.truePositiveRate, r.specificity,
                 r.falsePositiveMin_mm, r.falseNegativeMax_mm, r.positives, r.negatives);
  }
}

// Table 3 on standard error, in the paper's layout.
void PrintOverlay(const nlohmann::json& table) {
  std::fprintf(stderr,
               "emtrust evaluate: overlay errors in mm (layout of Feuerstein 2008, Table 3)\n");
  for (const char* group : {"Undistorted", "Distorted"}) {
    std::fprintf(stderr, "  %-22s %7s %6s %6s %6s %6s %6s\n", group, "frames", "min", "mean", "SD",
                 "RMS", "max");
    for (const auto& [estimator, s] : table[group].items()) {
      auto at = [&](const char* key) { return s[key].is_null() ? NAN : s[key].get<double>(); };
      std::fprintf(stderr, "  %-22s %7.0f %6.2f %6.2f %6.2f %6.2f %6.2f\n", estimator.c_str(),
                   at("Samples"), at("Min"), at("Mean"), at("SD"), at("RMS"), at("Max"));
    }
  }
}

// Table 3 into the summary and overlay.csv; returns why it is absent, or "".
std::string AddOverlay(const EvaluateOverlay& overlay, const EvaluateArguments& arguments,
                       const std::filesystem::path& folder, nlohmann::json* summary) {
  if (arguments.noVideo) return "the evaluation was run with --no-video";
  if (!overlay.ran()) return overlay.absentReason();
  (*summary)["Overlay"] = overlay.TableJson();
  (*summary)["OverlayFrames"] = overlay.FramesJson();
  overlay.WriteCsv((folder / "overlay.csv").string());
  PrintOverlay((*summary)["Overlay"]);
  return "";
}

// Table 2 for each distrust, side by side (roc-distrusts.png), δ's own being Table 2 proper.
nlohmann::json WriteRocByDistrust(const EvaluationPool& pool, const EvaluateArguments& arguments,
                                  const std::filesystem::path& folder) {
  nlohmann::json json;
  std::vector<RocPanel> panels;
  std::vector<DistrustScore> scores(kDistrustScores.begin(), kDistrustScores.end());
  if (pool.withModel() > 0) scores.push_back(DistrustScore::kTipDistrust);
  for (const DistrustScore score : scores) {
    std::vector<RocSummary> rocs = RocOf(pool.samples(), arguments.criteria_mm, score);
    json[KeyOf(score)] = RocJson(rocs);
    panels.push_back({std::string("ROC of ") + TitleOf(score), std::move(rocs)});
  }
  WriteRocPanels(panels, (folder / "roc-distrusts.png").string());
  return json;
}

// The tip error of every estimator, RMS by Distortion and overall, and the frame-to-frame
// jitter of the raw and the fused tip held still (estimators.csv, summary.json "Estimators").
nlohmann::json WriteEstimators(const EvaluationPool& pool, const std::filesystem::path& folder) {
  EstimatorTable table;
  for (const EvaluatedSample& s : pool.samples()) {
    if (s.hasModel()) {
      table.Add(s.distortion, {s.tipError_mm, s.tipRedundError_mm, s.tipModelError_mm,
                               s.tipFusedError_mm, s.tipShownError_mm, s.tipFusedSigma_mm});
    }
  }
  table.WriteCsv((folder / "estimators.csv").string());
  const JitterStatistics& jitter = pool.jitter();
  return {{"ErrorRms_mm", table.ToJson()},
          {"JitterHeld_mm",
           {{"TipToTracker", jitter.raw.rms()},
            {"TipFusedToTracker", jitter.fused.rms()},
            {"Pairs", jitter.fused.count}}}};
}

nlohmann::json TipDetectionJson(const EvaluationPool& pool, const TipEstimatorSettings& tip,
                                double errorLimit_mm) {
  return {
      {"Threshold_mm", tip.threshold_mm},
      {"SetsTheState", tip.source == DistrustSource::kTip},
      {"Table", DetectionJson(TipDetectionAt(pool.samples(), tip.threshold_mm, errorLimit_mm))}};
}

// What the user was shown of the tip against the raw tip, and the fused tip's σ on the samples
// CORRECTED by it (summary.json "ShownTip").
nlohmann::json ShownTipJson(const EvaluationPool& pool) {
  const ShownTipStatistics shown = ShownTipOf(pool.samples());
  const double samples = std::max<double>(1.0, double(shown.samples));
  return {{"Samples", shown.samples},
          {"Corrected", shown.corrected},
          {"WorseThanRawBy3mm", shown.worseBy3mm},
          {"WorseThanRawBy3mmShare", double(shown.worseBy3mm) / samples},
          {"WorseThanRawBy10mm", shown.worseBy10mm},
          {"WorstExcessOverRaw_mm", shown.worstExcess_mm},
          {"CorrectedWithin3Sigma", shown.correctedWithin3Sigma},
          {"CorrectedWithin3SigmaShare",
           double(shown.correctedWithin3Sigma) / std::max<double>(1.0, double(shown.corrected))}};
}

void PrintShownTip(const nlohmann::json& shown) {
  std::fprintf(stderr,
               "emtrust evaluate: the tip shown (fused where CORRECTED, else raw) against raw: "
               "worse by > 3 mm on %.0f of %.0f samples (%.2f %%), by > 10 mm on %.0f, at most "
               "by %.2f mm; %.0f CORRECTED, %.1f %% of them within 3 σ of the truth\n",
               shown["WorseThanRawBy3mm"].get<double>(), shown["Samples"].get<double>(),
               100.0 * shown["WorseThanRawBy3mmShare"].get<double>(),
               shown["WorseThanRawBy10mm"].get<double>(),
               shown["WorstExcessOverRaw_mm"].get<double>(), shown["Corrected"].get<double>(),
               100.0 * shown["CorrectedWithin3SigmaShare"].get<double>());
}

void PrintEstimators(const nlohmann::json& summary) {
  std::fprintf(stderr,
               "emtrust evaluate: tip position error by estimator, RMS in mm\n"
               "  %-10s %7s %9s %9s %9s %7s %9s %11s %9s\n",
               "distortion", "samples", "raw", "redundancy", "model", "fused", "(of n)",
               "raw there", "shown");
  for (const auto& [distortion, e] : summary["Estimators"]["ErrorRms_mm"].items()) {
    std::fprintf(stderr, "  %-10s %7.0f %9.2f %9.2f %9.2f %7.2f %9.0f %11.2f %9.2f\n",
                 distortion.c_str(), e["Samples"].get<double>(), e["TipToTracker"].get<double>(),
                 e["TipRedundToTracker"].get<double>(), e["TipModelToTracker"].get<double>(),
                 e["TipFusedToTracker"].get<double>(), e["FusedSamples"].get<double>(),
                 e["TipToTrackerWhereFused"].get<double>(), e["TipShown"].get<double>());
  }
  const nlohmann::json& jitter = summary["Estimators"]["JitterHeld_mm"];
  std::fprintf(stderr, "  jitter while held, RMS: raw %.2f mm, fused %.2f mm (%.0f pairs)\n",
               jitter["TipToTracker"].get<double>(), jitter["TipFusedToTracker"].get<double>(),
               jitter["Pairs"].get<double>());
}

void RunEvaluate(const EvaluateArguments& arguments) {
  GroundTruth truth = GroundTruth::kAuto;
  if (!ParseGroundTruth(arguments.groundTruth, &truth)) {
    throw InputError("--ground-truth", "", "auto, tipbody or simulator", arguments.groundTruth);
  }
  const EMTrustCalibration calibration =
      ReadCalibration(PlusConfiguration::Load(arguments.calibration));
  const DistrustSettings settings = MakeDistrustSettings(calibration, arguments.calibration);
  const std::optional<TipEstimatorSettings> tipSettings = MakeTipEstimatorSettings(calibration);
  RecordingsToEvaluate recordings;
  recordings.paths = arguments.recordings;
  recordings.calibration = &calibration;
  recordings.settings = settings;
  recordings.tipSettings = tipSettings;
  recordings.truth = truth;
  recordings.video = !arguments.noVideo;
  const PooledEvaluation pooled = EvaluateRecordings(recordings, arguments.jobs);
  const EvaluationPool& pool = pooled.pool;
  const EvaluateOverlay& overlay = pooled.overlay;
  if (pool.samples().empty()) {
    throw InputError(arguments.recordings.front(), "", "EM samples with a tip and ground truth",
                     "none (" + std::to_string(pool.unknown()) + " UNKNOWN)");
  }
  const std::filesystem::path folder(arguments.output);
  std::filesystem::create_directories(folder);
  const std::vector<RocSummary> rocs = RocOf(pool.samples(), arguments.criteria_mm);
  nlohmann::json summary;
  summary["Recordings"] = arguments.recordings;
  summary["Samples"] = pool.samples().size();
  summary["DistrustThreshold"] = settings.threshold;
  summary["Detection"] = WriteDetection(arguments, pool, settings.threshold, folder);
  summary["ROC"] = WriteRoc(rocs, folder);
  summary["ROCByDistrust"] = WriteRocByDistrust(pool, arguments, folder);
  if (tipSettings && pool.withModel() > 0) {
    summary["Estimators"] = WriteEstimators(pool, folder);
    summary["TipDetection"] = TipDetectionJson(pool, *tipSettings, arguments.errorLimit_mm);
    summary["ShownTip"] = ShownTipJson(pool);
  }
  summary["GroundTruth"] = {{"TipBody", pool.fromTipBody()},
                            {"Simulator", pool.fromSimulator()},
                            {"WithoutTruth", pool.withoutTruth()}};
  const std::string overlayAbsent = AddOverlay(overlay, arguments, folder, &summary);
  std::FILE* file = std::fopen((folder / "summary.json").string().c_str(), "w");
  if (!file || std::fputs((summary.dump(2) + "\n").c_str(), file) < 0 || std::fclose(file) != 0) {
    throw InputError((folder / "summary.json").string(), "", "a file that can be written", "");
  }
  const std::string page = WritePage(summary, overlayAbsent, folder);
  PrintRoc(rocs);
  if (summary.contains("Estimators")) PrintEstimators(summary);
  if (summary.contains("ShownTip")) PrintShownTip(summary["ShownTip"]);
  Warn("evaluate", std::to_string(pool.samples().size()) + " samples of " +
                       std::to_string(arguments.recordings.size()) +
                       " recording(s) (truth: " + std::to_string(pool.fromTipBody()) +
                       " from the tip body, " + std::to_string(pool.fromSimulator()) +
                       " from the simulator), " + std::to_string(pool.unknown()) +
                       " UNKNOWN left out; wrote " + arguments.output + ", its front page " + page);
  if (arguments.json) std::printf("%s\n", summary.dump().c_str());
  // Everything is written: a video cut short still fails the command, naming the frame.
  if (!overlay.videoError().empty()) throw InputError(overlay.videoError());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto arguments = std::make_shared<EvaluateArguments>();
  CLI::App* evaluate = app.add_subcommand(
      "evaluate",
      "The paper's detection table (Table 1) and ROC key figures and curves (Table 2, "
      "Figure 6) for recordings with ground truth (an optical tip body with the calibration's "
      "TipToTipBody, or the simulator's TipTrueToTracker), each evaluated as `emtrust detect` "
      "does, all pooled. Writes DIR/report.html (the front page: the tables beside the paper's, "
      "the plots, how to choose a threshold), detection.csv, roc.csv, roc-curves.csv, roc.png, "
      "roc-distrusts.png and summary.json.");
  evaluate->add_option("RECORDING", arguments->recordings, "PLUS sequence files")
      ->required()
      ->check(CLI::ExistingFile);
  evaluate->add_option("--calibration", arguments->calibration, "Calibration file")
      ->required()
      ->check(CLI::ExistingFile);
  evaluate->add_option("--output", arguments->output, "Folder for the tables and plots")
      ->required();
  evaluate
      ->add_option("--error-limit", arguments->errorLimit_mm,
                   "Tip error in mm above which a sample is erroneous in the detection table")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate
      ->add_option("--criteria", arguments->criteria_mm,
                   "Tip errors in mm to compute an ROC for, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate->add_option("--threshold", arguments->threshold,
                       "A distrust threshold to tabulate besides the calibrated one");
  evaluate
      ->add_option("--ground-truth", arguments->groundTruth,
                   "auto: per frame the tip body (TipBodyToTracker with the calibration's "
                   "TipToTipBody), else the simulator's TipTrueToTracker; tipbody; simulator")
      ->capture_default_str();
  evaluate->add_flag("--no-video", arguments->noVideo,
                     "Leave out Table 3 (the overlay errors in REC_Laparoscope.igs.mha)");
  evaluate->add_flag("--json", arguments->json, "Print the summary as JSON on standard output");
  evaluate
      ->add_option("--jobs", arguments->jobs,
                   "Recordings evaluated at once, each on a thread of its own; the results are "
                   "those of one after the other, bit for bit. Default: the number of cores")
      ->check(CLI::PositiveNumber);
  evaluate->callback([arguments] { RunEvaluate(*arguments); });
}

}  // namespace emtrust::cli
