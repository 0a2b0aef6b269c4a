// emtrust calibrate handeye RECORDING --output CALIB.xml [--json]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "JsonWriter.h"
#include "Pipeline/HandEyeSolve.h"
#include "Pipeline/RecordingDetector.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

struct HandEyeArguments {
  std::string recording;
  std::string output;
  bool json = false;
  double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg;
  std::string redundancyMethod = "Paper";
  double maxPoseGap_s = 0.1;
  TrackerNoise opticalNoise = kPaperOpticalNoise;
  TrackerNoise emNoise = kPaperEmNoise;
};

// The output file is updated in place when it exists (a device-set file keeps its devices).
PlusConfiguration OutputConfiguration(const std::string& path) {
  return std::filesystem::exists(path) ? PlusConfiguration::Load(path) : PlusConfiguration();
}

void PrintSummary(const HandEyeResult& result, int skipped, const std::string& output) {
  std::fprintf(stderr,
               "emtrust calibrate: %d stations used (%d frames skipped), %d motions "
               "(%d dropped)\n"
               "emtrust calibrate: residual RMS %.3f mm, %.3f deg; distrust threshold %.3f\n"
               "emtrust calibrate: wrote %s\n",
               result.stationsUsed, skipped, result.closedForm.axEqualsXb.motionsUsed,
               result.closedForm.axEqualsXb.motionsDroppedNearZero +
                   result.closedForm.axEqualsXb.motionsDroppedNearHalfTurn,
               result.residualRms_mm, result.residualRms_deg, result.distrustThreshold,
               output.c_str());
}

std::string SummaryJson(const HandEyeResult& result) {
  return JsonObject()
      .Matrix("ShaftToShaftBody", result.shaftToShaftBody.matrix())
      .Matrix("EmTrackerToEmBody", result.emTrackerToEmBody.matrix())
      .Number("DistrustThreshold", result.distrustThreshold)
      .Number("ResidualRms_mm", result.residualRms_mm)
      .Number("ResidualRms_deg", result.residualRms_deg)
      .Integer("Stations", result.stationsUsed)
      .str();
}

void RunHandEye(const HandEyeArguments& arguments) {
  HandEyeSolveSettings settings;
  if (!ParseRedundancyMethod(arguments.redundancyMethod.c_str(), &settings.redundancyMethod)) {
    throw InputError("--redundancy-method", "", "Paper or Rigid", arguments.redundancyMethod);
  }
  settings.rotationWeight_mmPerDeg = arguments.rotationWeight_mmPerDeg;
  settings.maxPoseGap_s = arguments.maxPoseGap_s;
  settings.opticalNoise = arguments.opticalNoise;
  settings.emNoise = arguments.emNoise;
  PlusConfiguration configuration = OutputConfiguration(arguments.output);
  const Sequence recording = ReadRecording(arguments.recording, "calibrate");
  RequireTransforms(
      recording, arguments.recording,
      {names::kShaftBodyToTracker, names::kEmBodyToTracker, names::kShaftToEmTracker});
  int skipped = 0;
  const std::vector<HandEyeStation> stations = StationsOf(recording, arguments.recording, &skipped);

  const HandEyeResult result = SolveHandEye(stations, settings, arguments.recording);
  WriteHandEyeResult(result, settings, &configuration);
  configuration.Save(arguments.output);

  PrintSummary(result, skipped, arguments.output);
  if (arguments.json) std::printf("%s\n", SummaryJson(result).c_str());
}

void AddHandEye(CLI::App& calibrate) {
  auto arguments = std::make_shared<HandEyeArguments>();
  CLI::App* handEye = calibrate.add_subcommand(
      "handeye",
      "Co-calibrate the optical and EM trackers from a recording of transducer stations: "
      "X = ShaftToShaftBody and Y = EmTrackerToEmBody (Daniilidis closed form, then a joint "
      "Levenberg-Marquardt refinement), and the distrust threshold. Each frame with valid "
      "ShaftBodyToTracker, EmBodyToTracker and ShaftToEmTracker is one station.");
  handEye->add_option("RECORDING", arguments->recording, "PLUS sequence file (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  handEye
      ->add_option("--output", arguments->output,
                   "Calibration file (PLUS configuration XML); updated in place if it exists")
      ->required();
  handEye->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  handEye
      ->add_option("--rotation-weight", arguments->rotationWeight_mmPerDeg,
                   "Weight w of the rotation in the distrust, mm per degree")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  handEye
      ->add_option("--redundancy-method", arguments->redundancyMethod,
                   "Tip correction stored in the calibration: Paper (eq. 3-4) or Rigid")
      ->capture_default_str();
  handEye
      ->add_option("--max-pose-gap", arguments->maxPoseGap_s,
                   "Largest time in seconds between an EM sample and the optical poses used")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  handEye
      ->add_option("--optical-noise-mm", arguments->opticalNoise.position_mm,
                   "Optical tracker RMS position noise per body")
      ->capture_default_str();
  handEye
      ->add_option("--optical-noise-deg", arguments->opticalNoise.rotation_deg,
                   "Optical tracker RMS orientation noise per body")
      ->capture_default_str();
  handEye
      ->add_option("--em-noise-mm", arguments->emNoise.position_mm, "EM tracker RMS position noise")
      ->capture_default_str();
  handEye
      ->add_option("--em-noise-deg", arguments->emNoise.rotation_deg,
                   "EM tracker RMS orientation noise")
      ->capture_default_str();
  handEye->callback([arguments] { RunHandEye(*arguments); });
}

}  // namespace

void AddCalibrateCommand(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrate the tracking setup");
  calibrate->require_subcommand(1);
  AddHandEye(*calibrate);
  AddTemporalCommand(*calibrate);
  AddUltrasoundCommand(*calibrate);
  AddTipAxisCommand(*calibrate);
  AddTipBodyCommand(*calibrate);
  AddBendingCommand(*calibrate);
  AddCameraCommand(*calibrate);
}

}  // namespace emtrust::cli
