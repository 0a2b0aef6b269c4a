// emtrust calibrate tipbody RECORDING --calibration CALIB.xml [--max-residual MM] [--json]
#include <CLI/CLI.hpp>
#include <cstdio>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/TipBodySolve.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

struct TipBodyArguments {
  std::string recording;
  std::string calibration;
  std::optional<double> maxResidual_mm;
  bool json = false;
  HandEyeSolveSettings settings;
};

void PrintSummary(const TipBodyResult& result, int skipped, const std::string& output) {
  std::fprintf(stderr,
               "emtrust calibrate: %d stations used (%d frames skipped); residual RMS %.3f mm, "
               "%.3f deg\n",
               result.stationsUsed, skipped, result.residualRms_mm, result.residualRms_deg);
  if (result.yDifference_mm) {
    std::fprintf(stderr,
                 "emtrust calibrate: EmTrackerToEmBody from this recording differs from the "
                 "calibration's by %.3f mm, %.3f deg\n",
                 *result.yDifference_mm, *result.yDifference_deg);
  }
  std::fprintf(stderr, "emtrust calibrate: wrote TipToTipBody to %s\n", output.c_str());
}

std::string SummaryJson(const TipBodyResult& result) {
  JsonObject json;
  json.Matrix("TipToTipBody", result.tipToTipBody.matrix())
      .Number("ResidualRms_mm", result.residualRms_mm)
      .Number("ResidualRms_deg", result.residualRms_deg)
      .Integer("Stations", result.stationsUsed);
  if (result.yDifference_mm) {
    json.Number("EmTrackerToEmBodyDifference_mm", *result.yDifference_mm)
        .Number("EmTrackerToEmBodyDifference_deg", *result.yDifference_deg);
  }
  return json.str();
}

void RunTipBody(const TipBodyArguments& arguments) {
  PlusConfiguration configuration = PlusConfiguration::Load(arguments.calibration);
  EMTrustCalibration calibration = ReadCalibration(configuration);
  const Sequence recording = ReadRecording(arguments.recording, "calibrate");
  RequireTransforms(recording, arguments.recording,
                    {names::kTipBodyToTracker, names::kEmBodyToTracker, names::kTipToEmTracker});
  int skipped = 0;
  const std::vector<HandEyeStation> stations = StationsOf(
      recording, arguments.recording, &skipped, names::kTipBodyToTracker, names::kTipToEmTracker);
  const double limit_mm =
      arguments.maxResidual_mm.value_or(TipBodyResidualLimit_mm(arguments.settings));
  const TipBodyResult result = SolveTipBody(
      stations, arguments.settings, calibration.emTrackerToEmBody, limit_mm, arguments.recording);
  calibration.tipToTipBody = result.tipToTipBody;
  calibration.tipToTipBodyError_mm = result.residualRms_mm;
  WriteCalibration(calibration, &configuration);
  configuration.Save(arguments.calibration);
  PrintSummary(result, skipped, arguments.calibration);
  if (arguments.json) std::printf("%s\n", SummaryJson(result).c_str());
}

}  // namespace

void AddTipBodyCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<TipBodyArguments>();
  CLI::App* command = calibrate.add_subcommand(
      "tipbody",
      "Co-calibrate the optical tip body of an evaluation to the tip sensor (TipToTipBody), by "
      "the hand-eye calibration of the shaft with the tip body and tip sensor in its place, "
      "from a recording in a clean field with the transducer held at varied orientations: "
      "frames with TipBodyToTracker, EmBodyToTracker and TipToEmTracker. Updates CALIB.xml.");
  command->add_option("RECORDING", arguments->recording, "PLUS sequence file (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--calibration", arguments->calibration,
                   "Calibration file (PLUS configuration XML) to add TipToTipBody to")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--max-residual", arguments->maxResidual_mm,
                      "Largest loop residual RMS in mm accepted (default: 3 × the noise the "
                      "loop carries, 4.5 mm at the paper's trackers)");
  command->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  command->callback([arguments] { RunTipBody(*arguments); });
}

}  // namespace emtrust::cli
