// emtrust calibrate temporal --fixed FIXED (--fixed-transform NAME | --fixed-video)
//   --moving MOVING --moving-transform NAME [--calibration CALIB.xml] [--moving-device ID] [--json]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "Core/Temporal/TemporalCalibration.h"
#include "IO/Config/PlusConfiguration.h"
#include "JsonWriter.h"
#include "Pipeline/RecordingSignal.h"
#include "RecordingInput.h"
#include "Vision/ReflectorLine.h"

namespace emtrust::cli {
namespace {

constexpr const char* kVerb = "calibrate temporal";

struct TemporalArguments {
  std::string fixed;
  std::string fixedTransform;
  bool fixedVideo = false;
  std::string moving;
  std::string movingTransform;
  std::string calibration;
  // PLUS's usual Id for the tracker device (its sample device sets, fCal's temporal calibration).
  std::string movingDevice = "TrackerDevice";
  bool json = false;
  TemporalCalibrationOptions options;
};

// The transform's signal (Pipeline/RecordingSignal.h), saying how it was derived if not stored.
MotionSignal TransformSignal(const Sequence& recording, const std::string& path,
                             const std::string& name, int* skipped) {
  std::string derivation;
  MotionSignal signal = TransformSignalOf(recording, path, name, skipped, &derivation);
  if (!derivation.empty()) Warn(kVerb, path + ": " + derivation);
  return signal;
}

// The depth of the first strong reflector (the water-tank bottom) in each B-scan, in pixels;
// frames without pixels or where no line is found are counted in `skipped`.
MotionSignal VideoSignal(SequenceStream& recording, const std::string& path, int* skipped) {
  const ImageGeometry& geometry = recording.geometry();
  if (!geometry.HasPixels() || geometry.components != 1 ||
      geometry.elementType != ElementType::kUInt8) {
    throw InputError(path, "frames", "8-bit grayscale B-scans for --fixed-video",
                     geometry.HasPixels() ? "another pixel type" : "no pixels");
  }
  const int width = static_cast<int>(geometry.width), height = static_cast<int>(geometry.height);
  MotionSignal signal;
  signal.unit = "px";
  std::string reason;
  for (std::size_t k = 0; k < recording.frameCount(); ++k) {
    const auto line = recording.frame(k).imageStatus == ImageStatus::kInvalid
                          ? std::nullopt
                          : DetectReflectorLine(recording.FramePixels(k), width, height, width,
                                                ReflectorLineOptions{}, &reason);
    if (!line) {
      ++*skipped;
      continue;
    }
    signal.time_s.push_back(recording.frame(k).timestamp_s);
    signal.value.push_back(line->depthAtCentre_px);
  }
  return signal;
}

MotionSignal FixedSignal(const TemporalArguments& arguments, int* skipped) {
  if (arguments.fixedVideo) {
    SequenceStream video = OpenRecording(arguments.fixed, "calibrate");
    return VideoSignal(video, arguments.fixed, skipped);
  }
  const Sequence recording = ReadRecording(arguments.fixed, "calibrate");
  return TransformSignal(recording, arguments.fixed, arguments.fixedTransform, skipped);
}

// The moving device's offset after calibration, as fCal sets it: the recording was made with
// the offset the calibration file holds (0 when it holds none), and the lag is taken off it.
double StoreOffset(const TemporalArguments& arguments, double movingLag_s) {
  PlusConfiguration configuration = std::filesystem::exists(arguments.calibration)
                                        ? PlusConfiguration::Load(arguments.calibration)
                                        : PlusConfiguration();
  const double previous_s = configuration.DeviceTimeOffset_s(arguments.movingDevice).value_or(0.0);
  const double offset_s = previous_s - movingLag_s;
  configuration.SetDeviceTimeOffset_s(arguments.movingDevice, offset_s);
  configuration.Save(arguments.calibration);
  std::fprintf(stderr, "emtrust %s: %s LocalTimeOffsetSec %.4f -> %.4f s in %s\n", kVerb,
               arguments.movingDevice.c_str(), previous_s, offset_s, arguments.calibration.c_str());
  return offset_s;
}

void RunTemporal(const TemporalArguments& arguments) {
  int fixedSkipped = 0, movingSkipped = 0;
  const MotionSignal fixed = FixedSignal(arguments, &fixedSkipped);
  const Sequence movingRecording = ReadRecording(arguments.moving, "calibrate");
  const MotionSignal moving =
      TransformSignal(movingRecording, arguments.moving, arguments.movingTransform, &movingSkipped);
  const TemporalCalibrationResult result = CalibrateTemporal(fixed, moving, arguments.options);
  std::fprintf(stderr,
               "emtrust %s: moving stream lags by %.4f s (correlation %.4f, RMS difference "
               "%.4f, overlap %.1f s%s); %d fixed and %d moving samples, %d and %d skipped\n",
               kVerb, result.movingLag_s, result.correlation, result.rmsDifference,
               result.overlap_s, result.signFlipped ? ", opposite axis sign" : "",
               result.fixedSamples, result.movingSamples, fixedSkipped, movingSkipped);
  if (!result.reliable) Warn(kVerb, "unreliable: " + result.warning);
  JsonObject json;
  json.Number("MovingLag_s", result.movingLag_s)
      .Number("Quality", result.correlation)
      .Number("RmsDifference", result.rmsDifference)
      .Boolean("Reliable", result.reliable)
      .Boolean("SignFlipped", result.signFlipped)
      .Number("Overlap_s", result.overlap_s)
      .Integer("FixedSamples", result.fixedSamples)
      .Integer("MovingSamples", result.movingSamples)
      .Integer("FixedSkipped", fixedSkipped)
      .Integer("MovingSkipped", movingSkipped);
  if (!arguments.calibration.empty()) {
    json.String("MovingDevice", arguments.movingDevice)
        .Number("LocalTimeOffsetSec", StoreOffset(arguments, result.movingLag_s));
  }
  if (arguments.json) std::printf("%s\n", json.str().c_str());
}

}  // namespace

void AddTemporalCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<TemporalArguments>();
  CLI::App* temporal = calibrate.add_subcommand(
      "temporal",
      "Time lag of a moving stream relative to a fixed one, from a recording of the tracked "
      "transducer moved up and down (Treece 2003): MovingLag_s > 0 when the moving stream's "
      "timestamps are late, as PLUS's TrackerLagSec. With --calibration, the moving device's "
      "LocalTimeOffsetSec becomes (its value there, 0 if none) - MovingLag_s, as fCal sets it.");
  temporal->add_option("--fixed", arguments->fixed, "Fixed stream recording (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  CLI::Option* fixedTransform = temporal->add_option(
      "--fixed-transform", arguments->fixedTransform,
      "Transform of the fixed stream, e.g. ProbeToReference (stored, inverted or composed "
      "through a common frame)");
  temporal
      ->add_flag("--fixed-video", arguments->fixedVideo,
                 "The fixed stream is B-scans of a water tank: its position is the depth of the "
                 "bottom (px); frames where it is not found are skipped")
      ->excludes(fixedTransform);
  temporal
      ->add_option("--moving", arguments->moving, "Moving stream recording (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  temporal
      ->add_option("--moving-transform", arguments->movingTransform,
                   "Transform of the moving stream")
      ->required();
  temporal->add_option("--calibration", arguments->calibration,
                       "PLUS configuration XML to store the moving device's LocalTimeOffsetSec "
                       "in; updated in place if it exists");
  temporal
      ->add_option("--moving-device", arguments->movingDevice,
                   "Id of the moving stream's Device in the configuration")
      ->capture_default_str();
  temporal->add_option("--max-lag", arguments->options.maxLag_s, "Search range ± in seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  temporal
      ->add_option("--min-motion-mm", arguments->options.minimumMotion_mm,
                   "Least RMS motion along the principal axis of a tracked stream")
      ->capture_default_str();
  temporal
      ->add_option("--min-motion-px", arguments->options.minimumMotion_px,
                   "Least RMS motion of the reflector depth in a video stream")
      ->capture_default_str();
  temporal->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  temporal->callback([arguments] {
    if (arguments->fixedTransform.empty() && !arguments->fixedVideo) {
      throw InputError("--fixed-transform or --fixed-video", "", "one of them", "neither");
    }
    RunTemporal(*arguments);
  });
}

}  // namespace emtrust::cli
