// emtrust calibrate ultrasound RECORDING --calibration CALIB.xml [--probe-transform NAME]
//   [--target-transform NAME] [--json]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "Commands.h"
#include "Core/Calibration/SingleWallCalibration.h"
#include "Core/Geometry/InputError.h"
#include "Core/Geometry/TransformName.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Pipeline/UltrasoundFrames.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

constexpr const char* kVerb = "calibrate ultrasound";

struct UltrasoundArguments {
  std::string recording;
  std::string calibration;
  std::string probeTransform = "TipToEmTracker";
  std::string targetTransform = "TargetToEmTracker";
  std::string poses;  // a separate tracker recording, if any
  double poseTimeOffset_s = 0.0;
  bool json = false;
  SingleWallOptions options;
  TargetSegmentation segmentation;
};

// Stores `image` as Image→<probe frame> (PLUS's ImageToProbe convention: pixel size in the
// matrix), keeping everything else in the file.
void Store(const UltrasoundArguments& arguments, const SingleWallResult& result) {
  PlusConfiguration configuration = std::filesystem::exists(arguments.calibration)
                                        ? PlusConfiguration::Load(arguments.calibration)
                                        : PlusConfiguration();
  CoordinateDefinition definition;
  definition.from = "Image";
  definition.to = TransformName::Parse(arguments.probeTransform).from;
  definition.matrix = result.image.Matrix();
  definition.error = result.residualRms_mm;
  definition.date = PlusDateNow();
  configuration.SetCoordinateDefinition(definition);
  configuration.Save(arguments.calibration);
  std::fprintf(stderr, "emtrust %s: wrote Image to %s into %s\n", kVerb, definition.to.c_str(),
               arguments.calibration.c_str());
}

void Report(const SingleWallResult& result, const UltrasoundFrames& frames) {
  std::fprintf(stderr,
               "emtrust %s: %zu wall frames (%d without a line, %d without a valid probe pose); "
               "%d inliers, wall distance RMS %.3f mm, max %.3f mm; orientation spread %.1f°; "
               "pixel size %.5f x %.5f mm; corner uncertainty %.3f mm (1 sigma)\n",
               kVerb, frames.wall.size(), frames.withoutLine, frames.withoutPose, result.inliers,
               result.residualRms_mm, result.residualMax_mm, result.orientationSpread_deg,
               result.image.spacing_mm.x(), result.image.spacing_mm.y(),
               result.cornerUncertainty_mm);
}

void AddCheck(SequenceStream& recording, const UltrasoundFrames& frames,
              const UltrasoundArguments& arguments, const SingleWallResult& result,
              JsonObject* json) {
  const SegmentedTargets segmented =
      SegmentTargets(recording, frames, result.image, arguments.segmentation);
  json->Integer("CheckFrames", static_cast<long long>(frames.check.size()))
      .Integer("CheckOutOfPlane", segmented.outOfPlane)
      .Integer("CheckNotFound", segmented.notFound);
  if (segmented.targets.empty()) {
    Warn(kVerb, "accuracy check: no target segmented in " + std::to_string(frames.check.size()) +
                    " check frames");
    return;
  }
  // The paper's figures are per held target; per frame they also hold the tracker's jitter.
  const std::vector<PointTargetObservation> holds = AverageHolds(segmented.targets);
  const PointAccuracy accuracy = CheckPointTargets(result.image, holds);
  const PointAccuracy perFrame = CheckPointTargets(result.image, segmented.targets);
  std::fprintf(stderr,
               "emtrust %s: accuracy check on %zu held targets (%zu frames): RMS %.2f mm, SD "
               "%.2f mm, max %.2f mm; per frame RMS %.2f mm (%d out of the image plane, %d not "
               "found)\n",
               kVerb, holds.size(), segmented.targets.size(), accuracy.rms_mm, accuracy.sd_mm,
               accuracy.max_mm, perFrame.rms_mm, segmented.outOfPlane, segmented.notFound);
  json->Integer("CheckTargets", static_cast<long long>(holds.size()))
      .Integer("CheckTargetFrames", static_cast<long long>(segmented.targets.size()))
      .Number("CheckFrameRms_mm", perFrame.rms_mm)
      .Number("CheckRms_mm", accuracy.rms_mm)
      .Number("CheckSd_mm", accuracy.sd_mm)
      .Number("CheckMax_mm", accuracy.max_mm);
}

UltrasoundFrames FramesOf(SequenceStream& recording, const UltrasoundArguments& arguments) {
  if (arguments.poses.empty()) {
    return UltrasoundFramesOf(recording, arguments.recording, arguments.probeTransform,
                              arguments.targetTransform);
  }
  const Sequence poses = ReadRecording(arguments.poses, "calibrate");
  return UltrasoundFramesOf(recording, arguments.recording,
                            {&poses, arguments.poses, arguments.poseTimeOffset_s},
                            arguments.probeTransform);
}

void RunUltrasound(const UltrasoundArguments& arguments) {
  SequenceStream recording = OpenRecording(arguments.recording, "calibrate");
  const UltrasoundFrames frames = FramesOf(recording, arguments);
  if (!frames.probeDerivation.empty())
    Warn(kVerb, arguments.recording + ": " + frames.probeDerivation);
  SingleWallResult result;
  try {
    result = CalibrateSingleWall(frames.wall, frames.imageSize_px, arguments.options);
  } catch (const InputError& error) {
    throw InputError(arguments.recording + ": " + error.what());
  }
  Report(result, frames);
  JsonObject json;
  json.Matrix("ImageToProbe", result.image.Matrix())
      .Number("PixelSpacingX_mm", result.image.spacing_mm.x())
      .Number("PixelSpacingY_mm", result.image.spacing_mm.y())
      .Number("ResidualRms_mm", result.residualRms_mm)
      .Number("ResidualMax_mm", result.residualMax_mm)
      .Number("CornerUncertainty_mm", result.cornerUncertainty_mm)
      .Number("OrientationSpread_deg", result.orientationSpread_deg)
      .Integer("WallFrames", static_cast<long long>(frames.wall.size()))
      .Integer("Inliers", result.inliers)
      .Integer("FramesWithoutLine", frames.withoutLine)
      .Integer("FramesWithoutPose", frames.withoutPose);
  if (!frames.check.empty()) AddCheck(recording, frames, arguments, result, &json);
  Store(arguments, result);
  if (arguments.json) std::printf("%s\n", json.str().c_str());
}

}  // namespace

void AddUltrasoundCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<UltrasoundArguments>();
  CLI::App* command = calibrate.add_subcommand(
      "ultrasound",
      "Single-wall ultrasound calibration: ImageToProbe with the pixel sizes from B-scans of a "
      "membrane or tank bottom seen from at least 40 probe poses, tilted and turned (Prager "
      "1998). Frames with a valid target transform are the accuracy check instead: the target "
      "is segmented near its predicted pixel, and RMS, SD and maximum error are reported.");
  command
      ->add_option("recording", arguments->recording,
                   "B-scans with the probe's pose (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--calibration", arguments->calibration,
                   "PLUS configuration XML to store Image to <probe frame> in; updated in place if "
                   "it exists")
      ->required();
  command
      ->add_option("--probe-transform", arguments->probeTransform,
                   "The probe sensor's pose (stored, inverted or composed through a common frame)")
      ->capture_default_str();
  command
      ->add_option("--target-transform", arguments->targetTransform,
                   "The check target's pose in the probe transform's reference frame")
      ->capture_default_str();
  command
      ->add_option("--poses", arguments->poses,
                   "Take the probe poses from this tracker recording instead, interpolated at "
                   "each B-scan's timestamp (PLUS's separate video and tracker buffers; no check "
                   "frames then)")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--pose-time-offset", arguments->poseTimeOffset_s,
                   "Seconds added to a B-scan's timestamp to look its pose up in --poses (minus "
                   "the tracker's lag from calibrate temporal)")
      ->capture_default_str();
  command
      ->add_option("--min-observations", arguments->options.minimumObservations,
                   "Least number of wall frames")
      ->capture_default_str();
  command
      ->add_option("--max-corner-uncertainty-mm", arguments->options.maximumCornerUncertainty_mm,
                   "Refuse when an image corner's 1-sigma uncertainty exceeds this")
      ->capture_default_str();
  command->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  command->callback([arguments] { RunUltrasound(*arguments); });
}

}  // namespace emtrust::cli
