// emtrust calibrate bending RECORDING --calibration CALIB.xml [--json]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "Commands.h"
#include "Core/Calibration/BendingCalibration.h"
#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Pipeline/RecordedPose.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/TipDistrustCalibration.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

struct BendingArguments {
  std::string recording;
  std::string calibration;
  bool json = false;
  double falseAlarmRate = 0.01;
  double emNoise_mm = 1.4;
};

// TipToShaft = ShaftToEmTracker⁻¹ · TipToEmTracker of every frame where both are valid, rigid.
std::vector<Rigid3> TipToShaftPoses(const Sequence& recording, const std::string& path,
                                    int* skipped) {
  std::vector<Rigid3> poses;
  *skipped = 0;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const SequenceFrame& frame = recording.frame(i);
    Rigid3 shaft, tip;
    std::string problem;
    const bool valid =
        IsValid(RecordedPose(frame, i, names::kShaftToEmTracker, path, &shaft, &problem)) &&
        IsValid(RecordedPose(frame, i, names::kTipToEmTracker, path, &tip, &problem));
    if (!problem.empty()) Warn("calibrate", problem + "; frame skipped");
    if (valid) {
      poses.push_back(shaft.inverse() * tip);
    } else {
      ++*skipped;
    }
  }
  return poses;
}

void PrintSummary(const BendingCalibrationResult& result, int skipped, const std::string& output) {
  std::fprintf(stderr,
               "emtrust calibrate: %d samples used (%d frames skipped); bending section %.2f mm "
               "long; residual RMS %.3f mm, %.3f deg; the model's own error %.2f mm\n"
               "emtrust calibrate: range covered a %.1f..%.1f deg, b %.1f..%.1f deg\n"
               "emtrust calibrate: wrote the bending model to %s\n",
               result.samples, skipped, result.model.length_mm, result.residualRms_mm,
               result.residualRms_deg, result.modelError_mm, DegFromRad(result.minimum.a_rad),
               DegFromRad(result.maximum.a_rad), DegFromRad(result.minimum.b_rad),
               DegFromRad(result.maximum.b_rad), output.c_str());
}

// The tip distrust's noise and threshold on the same clean sweep, where the calibration has the
// hand-eye transforms and the recording the optical poses; otherwise, or when the sweep has too
// few samples with them, says why it is left out and keeps the bending model without it.
void CheckTipDistrust(const BendingArguments& arguments, const EMTrustCalibration& calibration,
                      const Sequence& recording, BendingCalibrationRecord* record) {
  if (!calibration.shaftToShaftBody || !calibration.emTrackerToEmBody ||
      !calibration.distrustThreshold || !Holds(recording, names::kShaftBodyToTracker) ||
      !Holds(recording, names::kEmBodyToTracker)) {
    Warn("calibrate", "no tip distrust threshold: it needs the hand-eye calibration in " +
                          arguments.calibration +
                          " and ShaftBodyToTracker and EmBodyToTracker in " + arguments.recording +
                          "; the state stays with the shaft's distrust");
    return;
  }
  EMTrustCalibration withModel = calibration;
  withModel.bending = *record;
  TipDistrustCalibration tip;
  try {
    tip = CalibrateTipDistrust(recording, MakeDistrustSettings(calibration, arguments.calibration),
                               *MakeTipEstimatorSettings(withModel), arguments.falseAlarmRate,
                               arguments.recording);
  } catch (const InputError& error) {
    Warn("calibrate", std::string("no tip distrust threshold: ") + error.what() +
                          "; the state stays with the shaft's distrust");
    return;
  }
  record->tipNoise_mm = tip.noise_mm;
  record->tipNoise_deg = tip.noise_deg;
  record->tipDistrustThreshold_mm = tip.threshold_mm;
  record->falseAlarmRate = arguments.falseAlarmRate;
  std::fprintf(stderr,
               "emtrust calibrate: the raw tip against the model from the shaft's optical pose, "
               "%ld samples: noise %.3f mm, %.3f deg per pose; tip distrust threshold %.3f mm "
               "(false alarms %.2g on this clean sweep)\n",
               tip.samples, tip.noise_mm, tip.noise_deg, tip.threshold_mm,
               arguments.falseAlarmRate);
}

std::string SummaryJson(const BendingCalibrationResult& result,
                        const BendingCalibrationRecord& record) {
  JsonObject json;
  json.Matrix("BendBaseToShaft", result.model.bendBaseToShaft.matrix())
      .Matrix("TipToBendEnd", result.model.tipToBendEnd.matrix())
      .Number("Length_mm", result.model.length_mm)
      .Number("ResidualRms_mm", result.residualRms_mm)
      .Number("ResidualRms_deg", result.residualRms_deg)
      .Number("ModelError_mm", result.modelError_mm)
      .Number("MinA_deg", DegFromRad(result.minimum.a_rad))
      .Number("MaxA_deg", DegFromRad(result.maximum.a_rad))
      .Number("MinB_deg", DegFromRad(result.minimum.b_rad))
      .Number("MaxB_deg", DegFromRad(result.maximum.b_rad))
      .Integer("Samples", result.samples);
  if (record.tipDistrustThreshold_mm) {
    json.Number("TipNoise_mm", record.tipNoise_mm)
        .Number("TipNoise_deg", record.tipNoise_deg)
        .Number("TipDistrustThreshold_mm", *record.tipDistrustThreshold_mm)
        .Number("FalseAlarmRate", record.falseAlarmRate);
  }
  return json.str();
}

void RunBending(const BendingArguments& arguments) {
  PlusConfiguration configuration = PlusConfiguration::Load(arguments.calibration);
  EMTrustCalibration calibration = ReadCalibration(configuration);
  const Sequence recording = ReadRecording(arguments.recording, "calibrate");
  RequireTransforms(recording, arguments.recording,
                    {names::kShaftToEmTracker, names::kTipToEmTracker});
  int skipped = 0;
  const std::vector<Rigid3> poses = TipToShaftPoses(recording, arguments.recording, &skipped);
  BendingCalibrationResult result;
  try {
    BendingCalibrationOptions options;
    options.positionNoise_mm = std::sqrt(2.0) * arguments.emNoise_mm;  // two sensors' poses
    result = CalibrateBending(poses, options);
  } catch (const InputError& error) {
    throw InputError(arguments.recording + ": " + error.what());
  }
  BendingCalibrationRecord record;
  record.model = result.model;
  record.minimum = result.minimum;
  record.maximum = result.maximum;
  record.residualRms_mm = result.residualRms_mm;
  record.residualRms_deg = result.residualRms_deg;
  record.modelError_mm = result.modelError_mm;
  CheckTipDistrust(arguments, calibration, recording, &record);
  calibration.bending = record;
  WriteCalibration(calibration, &configuration);
  configuration.Save(arguments.calibration);
  PrintSummary(result, skipped, arguments.calibration);
  if (arguments.json) std::printf("%s\n", SummaryJson(result, record).c_str());
}

}  // namespace

void AddBendingCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<BendingArguments>();
  CLI::App* command = calibrate.add_subcommand(
      "bending",
      "Calibrate the flexible tip's bending model (the tip sensor's pose on the shaft sensor as "
      "a constant-curvature section of unknown length, a hinge at length 0, with both sensors' "
      "mounts) from a recording of the tip steered through its range both ways in a clean "
      "field: frames with ShaftToEmTracker and TipToEmTracker. Updates CALIB.xml.");
  command->add_option("RECORDING", arguments->recording, "PLUS sequence file (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--calibration", arguments->calibration,
                   "Calibration file (PLUS configuration XML) to add the bending model to")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  command
      ->add_option("--em-noise", arguments->emNoise_mm,
                   "The EM tracker's stated position noise per sensor, RMS in mm: what of the "
                   "sweep's residual it does not explain is the model's own error")
      ->check(CLI::Range(0.01, 20.0))
      ->capture_default_str();
  command
      ->add_option("--false-alarm-rate", arguments->falseAlarmRate,
                   "Share of this clean sweep's samples above the tip distrust's threshold")
      ->check(CLI::Range(1e-4, 0.5))
      ->capture_default_str();
  command->callback([arguments] { RunBending(*arguments); });
}

}  // namespace emtrust::cli
