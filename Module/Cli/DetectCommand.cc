// emtrust detect RECORDING --calibration CALIB.xml --output OUT.csv|OUT.igs.mha [--json]
//                [--video VIDEO.igs.mha] [--no-video]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "Core/Tracking/DetectionStatistics.h"
#include "CsvWriter.h"
#include "DetectVision.h"
#include "DetectionOutput.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/TipSearch.h"
#include "Progress.h"
#include "RecordingInput.h"
#include "Report/EstimatorTable.h"
#include "Vision/VisionCorrection.h"

namespace emtrust::cli {
namespace {

struct DetectArguments {
  std::string recording;
  std::string calibration;
  std::string output;
  bool json = false;
  double errorLimit_mm = 2.0;
  std::string redundancyMethod;  // empty: the calibration file's
  std::string video;             // empty: REC_Laparoscope.igs.mha beside the recording
  bool noVideo = false;
  std::string distrustSource;  // empty: the calibration's
};

// What the summary reports: state counts, and against ground truth when the recording has it.
struct DetectSummary {
  long samples = 0;
  long ok = 0;
  long distorted = 0;
  long corrected = 0;
  long unknown = 0;
  DetectionTable table;
  EstimatorTable estimators;

  explicit DetectSummary(double errorLimit_mm) : table(errorLimit_mm) {}
  void Add(const FrameDetection& detection);
  void Print(const DistrustSettings& settings) const;
  std::string Json(const DistrustSettings& settings, const DetectVision& vision) const;
};

void DetectSummary::Add(const FrameDetection& detection) {
  const SampleResult& sample = detection.sample;
  ++samples;
  ++(sample.state == TrustState::kOk          ? ok
     : sample.state == TrustState::kDistorted ? distorted
     : sample.state == TrustState::kCorrected ? corrected
                                              : unknown);
  if (detection.tipTrueToTracker == nullptr || !sample.hasTip ||
      sample.state == TrustState::kUnknown) {
    return;
  }
  const Eigen::Vector3d truth = detection.tipTrueToTracker->translation();
  const std::string* field = FindField(detection.frame->fields, "Distortion");
  const std::string distortion = field != nullptr ? *field : "all";
  table.Add(distortion, sample.state != TrustState::kOk,
            (sample.tipToTracker.translation() - truth).norm(),
            (sample.tipRedundToTracker.translation() - truth).norm());
  if (!sample.hasModel) return;
  auto error = [&](const Rigid3& tip) { return (tip.translation() - truth).norm(); };
  const double fused_mm =
      sample.hasFused ? error(sample.tipFusedToTracker) : std::numeric_limits<double>::quiet_NaN();
  estimators.Add(distortion,
                 {error(sample.tipToTracker), error(sample.tipRedundToTracker),
                  error(sample.tipModelToTracker), fused_mm,
                  sample.state == TrustState::kCorrected ? fused_mm : error(sample.tipToTracker),
                  sample.hasFused ? sample.tipFusedSigma_mm : fused_mm});
}

void PrintRow(const DetectionRow& row) {
  const DetectionCounts& c = row.counts;
  std::fprintf(stderr, "  %-10s %-9s %6.1f%% %6.1f%%   %9.2f %9.2f\n", row.distortion.c_str(),
               "positive", 100 * c.Share(c.truePositive), 100 * c.Share(c.falsePositive),
               row.error.rms(), row.correctedError.rms());
  std::fprintf(stderr, "  %-10s %-9s %6.1f%% %6.1f%%   %9.2f %9.2f\n", "", "negative",
               100 * c.Share(c.trueNegative), 100 * c.Share(c.falseNegative), row.error.maximum,
               row.correctedError.maximum);
}

void DetectSummary::Print(const DistrustSettings& settings) const {
  const double share = samples == 0 ? 0.0 : 100.0 * (distorted + corrected) / double(samples);
  std::fprintf(stderr,
               "emtrust detect: %ld EM samples: %ld OK, %ld DISTORTED, %ld CORRECTED (%.1f%% "
               "flagged), %ld UNKNOWN; threshold %.3f\n",
               samples, ok, distorted, corrected, share, unknown, settings.threshold);
  if (table.rows().empty()) return;
  std::fprintf(stderr,
               "emtrust detect: detection against a true tip error > %.1f mm (layout of "
               "Feuerstein 2008, Table 1),\n"
               "  and the tip position error in mm, RMS (first line) and maximum (second line),\n"
               "  raw and %s-corrected:\n"
               "  %-10s %-9s %7s %7s   %9s %9s\n",
               table.errorLimit_mm(), ToString(settings.redundancyMethod), "distortion", "", "true",
               "false", "raw", "corrected");
  for (const DetectionRow& row : table.rows()) PrintRow(row);
  PrintRow(table.Overall());
  if (estimators.empty()) return;
  std::fprintf(stderr,
               "emtrust detect: tip position error in mm, RMS, of every estimate:\n"
               "  %-10s %9s %10s %9s %9s %9s\n",
               "distortion", "raw", "redundancy", "model", "fused", "fused σ");
  std::vector<EstimatorTable::Row> rows = estimators.rows();
  rows.push_back(estimators.Overall());
  for (const EstimatorTable::Row& row : rows) {
    std::fprintf(stderr, "  %-10s %9.2f %10.2f %9.2f %9.2f %9.2f\n", row.distortion.c_str(),
                 row.errors[EstimatorTable::kRaw].rms(),
                 row.errors[EstimatorTable::kRedundancy].rms(),
                 row.errors[EstimatorTable::kModel].rms(), row.errors[EstimatorTable::kFused].rms(),
                 row.errors[EstimatorTable::kFusedSigma].rms());
  }
}

std::string DetectSummary::Json(const DistrustSettings& settings,
                                const DetectVision& vision) const {
  JsonObject json;
  json.Integer("Samples", samples)
      .Integer("Ok", ok)
      .Integer("Distorted", distorted)
      .Integer("CorrectedSamples", corrected)
      .Integer("Unknown", unknown)
      .Number("DistrustThreshold", settings.threshold);
  if (!table.rows().empty()) {
    const DetectionRow all = table.Overall();
    const DetectionCounts& c = all.counts;
    json.Number("TipErrorRms_mm", all.error.rms())
        .Number("TipRedundErrorRms_mm", all.correctedError.rms())
        .Number("TruePositive", c.Share(c.truePositive))
        .Number("FalsePositive", c.Share(c.falsePositive))
        .Number("TrueNegative", c.Share(c.trueNegative))
        .Number("FalseNegative", c.Share(c.falseNegative));
  }
  if (!estimators.empty()) {
    const EstimatorTable::Row all = estimators.Overall();
    json.Number("TipModelErrorRms_mm", all.errors[EstimatorTable::kModel].rms())
        .Number("TipFusedErrorRms_mm", all.errors[EstimatorTable::kFused].rms());
  }
  vision.AddJson(&json);
  return json.str();
}

void RunDetect(const DetectArguments& arguments) {
  const EMTrustCalibration calibration =
      ReadCalibration(PlusConfiguration::Load(arguments.calibration));
  DistrustSettings settings = MakeDistrustSettings(calibration, arguments.calibration);
  if (!arguments.redundancyMethod.empty() &&
      !ParseRedundancyMethod(arguments.redundancyMethod.c_str(), &settings.redundancyMethod)) {
    throw InputError("--redundancy-method", "", "Paper or Rigid", arguments.redundancyMethod);
  }
  const std::string videoPath =
      DetectVision::ChooseVideo(arguments.recording, arguments.video, arguments.noVideo);
  const Sequence recording = ReadRecording(arguments.recording, "detect");
  RequireTransforms(recording, arguments.recording, {names::kShaftToEmTracker});
  std::optional<TipEstimatorSettings> tipSettings = MakeTipEstimatorSettings(calibration);
  if (!arguments.distrustSource.empty()) {
    DistrustSource source;
    if (!ParseDistrustSource(arguments.distrustSource.c_str(), &source)) {
      throw InputError("--distrust-source", "", "Shaft or Tip", arguments.distrustSource);
    }
    if (source == DistrustSource::kTip && !tipSettings) {
      throw InputError(arguments.calibration, "EMTrustBending",
                       "a bending calibration for --distrust-source Tip (run emtrust calibrate "
                       "bending)",
                       "none");
    }
    if (tipSettings) tipSettings->source = source;
  }
  // With a bending calibration the video is searched around each sample's fused tip, from a
  // pass without it; the vision tips then join the fusion.
  std::vector<TipSearch> searches;
  if (tipSettings && !videoPath.empty()) {
    searches = RecordingTipSearches(recording, settings, *tipSettings,
                                    VisionCorrectionOptions().roiMargin_mm, arguments.recording);
  }
  const DetectVision vision(videoPath, calibration, recording, std::move(searches));
  std::unique_ptr<DetectionOutput> output =
      OpenDetectionOutput(arguments.output, recording, tipSettings.has_value());

  DetectSummary summary(arguments.errorLimit_mm);
  Progress progress("emtrust detect", recording.frameCount());
  int warnings = 0;
  RecordingDetector detector(settings, arguments.recording);
  if (tipSettings) {
    detector.SetTipEstimator(*tipSettings, [&vision](std::size_t frameIndex) -> const Rigid3* {
      const VisionCell* cell = vision.CellOf(frameIndex);
      return cell != nullptr && cell->corrected ? &cell->tipVisionToTracker : nullptr;
    });
  }
  detector.Run(
      recording,
      [&](const FrameDetection& detection) {
        output->Add(detection, vision.CellOf(detection.frameIndex));
        summary.Add(detection);
      },
      [&](const std::string& message) {
        if (++warnings <= 5) Warn("detect", message);
      },
      [&](std::size_t done) { progress.Update(done); });
  if (warnings > 5)
    Warn("detect",
         std::to_string(warnings) + " warnings in all (frames skipped or taken as INVALID)");
  output->Close();
  summary.Print(settings);
  vision.Print();
  Warn("detect", "wrote " + arguments.output);
  if (arguments.json) std::printf("%s\n", summary.Json(settings, vision).c_str());
  // The output is written: a video cut short still fails the command, naming the frame.
  if (!vision.videoError().empty()) throw InputError(vision.videoError());
}

}  // namespace

void AddDetectCommand(CLI::App& app) {
  auto arguments = std::make_shared<DetectArguments>();
  CLI::App* detect = app.add_subcommand(
      "detect",
      "Compute the distrust of every shaft-sensor sample of a recording and correct the tip "
      "sensor by redundancy, and, with a tracked laparoscope video, by vision "
      "(TipVisionToTracker). Writes one CSV row per frame with ShaftToEmTracker, or, for an "
      ".igs.mha/.igs.nrrd output, the recording with the results added to each frame.");
  detect->add_option("RECORDING", arguments->recording, "PLUS sequence file (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  detect
      ->add_option("--calibration", arguments->calibration,
                   "Calibration file from emtrust calibrate handeye")
      ->required()
      ->check(CLI::ExistingFile);
  detect->add_option("--output", arguments->output, "OUT.csv, or OUT.igs.mha / OUT.igs.nrrd")
      ->required();
  detect->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  detect
      ->add_option("--error-limit", arguments->errorLimit_mm,
                   "True tip error in mm above which a sample counts as erroneous in the "
                   "summary (recordings with ground truth only)")
      ->capture_default_str();
  detect->add_option("--redundancy-method", arguments->redundancyMethod,
                     "Tip correction: Paper (eq. 3-4) or Rigid; default: the calibration's");
  detect->add_option("--video", arguments->video,
                     "Tracked laparoscope video (PLUS .igs.mha) for the vision-based correction "
                     "(TipVisionToTracker, VisionReason); default: REC_Laparoscope.igs.mha "
                     "beside RECORDING when present");
  detect->add_flag("--no-video", arguments->noVideo, "No vision-based correction")
      ->excludes("--video");
  detect->add_option("--distrust-source", arguments->distrustSource,
                     "What sets the state with a bending calibration: Shaft (the paper's delta) "
                     "or Tip (TipDistrust_mm); default: the calibration's");
  detect->callback([arguments] { RunDetect(*arguments); });
}

}  // namespace emtrust::cli
