// emtrust calibrate tipaxis RECORDING --calibration CALIB.xml [--json]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "Core/Calibration/TipAxisCalibration.h"
#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Pipeline/RecordedPose.h"
#include "Pipeline/RecordingDetector.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

constexpr const char* kCylinderToEmTracker = "CylinderToEmTracker";

struct TipAxisArguments {
  std::string recording;
  std::string calibration;
  bool json = false;
  TipAxisOptions options;
};

// The cylinder sensor's positions in Tip coordinates, in time order, and the shaft sensor's
// mean position there (behind the tip: it gives d its sign).
struct TipAxisSamples {
  std::vector<double> time_s;
  std::vector<Eigen::Vector3d> cylinder_mm;
  Eigen::Vector3d shaftSum_mm = Eigen::Vector3d::Zero();
  int shaftCount = 0;
};

bool ValidPose(const SequenceFrame& frame, std::size_t index, const char* name,
               const std::string& path, Rigid3* pose) {
  std::string problem;
  const TransformStatus status = RecordedPose(frame, index, name, path, pose, &problem);
  if (!problem.empty()) Warn("calibrate", problem + "; frame skipped");
  return problem.empty() && IsValid(status);
}

TipAxisSamples SamplesOf(const Sequence& recording, const std::string& path) {
  TipAxisSamples samples;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const SequenceFrame& frame = recording.frame(i);
    Rigid3 tip, cylinder, shaft;
    if (!ValidPose(frame, i, names::kTipToEmTracker, path, &tip) ||
        !ValidPose(frame, i, kCylinderToEmTracker, path, &cylinder)) {
      continue;
    }
    const Rigid3 emTrackerToTip = tip.inverse();
    samples.time_s.push_back(frame.timestamp_s);
    samples.cylinder_mm.push_back(emTrackerToTip * cylinder.translation());
    if (FindTransform(frame, names::kShaftToEmTracker) != nullptr &&
        ValidPose(frame, i, names::kShaftToEmTracker, path, &shaft)) {
      samples.shaftSum_mm += emTrackerToTip * shaft.translation();
      ++samples.shaftCount;
    }
  }
  return samples;
}

// The two turns are recorded with a pause between them (the cylinder is flipped by hand): they
// are split at the longest gap between consecutive samples, which must stand out from the
// sampling interval.
std::size_t SplitAtFlip(const TipAxisSamples& samples, const std::string& path) {
  if (samples.time_s.size() < 10) {
    throw InputError(path, "CylinderToEmTracker with TipToEmTracker", "two recorded turns",
                     std::to_string(samples.time_s.size()) + " valid frames");
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < samples.time_s.size(); ++i) {
    gaps.push_back(samples.time_s[i] - samples.time_s[i - 1]);
  }
  const std::size_t longest =
      std::size_t(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
  const double longest_s = gaps[longest];
  std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
  const double median_s = gaps[gaps.size() / 2];
  if (!(longest_s > 10.0 * median_s)) {
    throw InputError(path, "timestamps",
                     "a pause between the two turns (the cylinder flipped, not recorded)",
                     "no gap longer than " + std::to_string(longest_s) + " s");
  }
  return longest + 1;
}

void PrintSummary(const TipAxisCalibrationResult& r, const std::string& output) {
  for (const Circle3* c : {&r.first, &r.second}) {
    std::fprintf(stderr,
                 "emtrust calibrate: turn %s: radius %.2f mm, arc %.0f deg, residual RMS %.3f mm, "
                 "%d inliers, %d outliers\n",
                 c == &r.first ? "1" : "2 (flipped)", c->radius_mm, c->arc_deg, c->residualRms_mm,
                 c->inliers, c->outliers);
  }
  std::fprintf(stderr,
               "emtrust calibrate: tip axis b = (%.3f %.3f %.3f) mm, d = (%.5f %.5f %.5f); planes "
               "tilted %.2f deg from it\nemtrust calibrate: wrote %s\n",
               r.base_mm.x(), r.base_mm.y(), r.base_mm.z(), r.direction.x(), r.direction.y(),
               r.direction.z(), r.normalTilt_deg, output.c_str());
}

void RunTipAxis(const TipAxisArguments& arguments) {
  PlusConfiguration configuration = std::filesystem::exists(arguments.calibration)
                                        ? PlusConfiguration::Load(arguments.calibration)
                                        : PlusConfiguration();
  EMTrustCalibration calibration = ReadCalibration(configuration);
  const Sequence recording = ReadRecording(arguments.recording, "calibrate");
  RequireTransforms(recording, arguments.recording, {names::kTipToEmTracker, kCylinderToEmTracker});
  TipAxisSamples samples = SamplesOf(recording, arguments.recording);
  const std::size_t split = SplitAtFlip(samples, arguments.recording);
  const std::vector<Eigen::Vector3d> first(samples.cylinder_mm.begin(),
                                           samples.cylinder_mm.begin() + long(split));
  const std::vector<Eigen::Vector3d> second(samples.cylinder_mm.begin() + long(split),
                                            samples.cylinder_mm.end());
  std::optional<Eigen::Vector3d> shaft;
  if (samples.shaftCount > 0) shaft = samples.shaftSum_mm / samples.shaftCount;
  TipAxisCalibrationResult result;
  try {
    result = CalibrateTipAxis(first, second, shaft, arguments.options);
  } catch (const InputError& error) {
    throw InputError(arguments.recording + ": " + error.what());
  }
  calibration.tipAxisBase_mm = result.base_mm;
  calibration.tipAxisDirection = result.direction;
  WriteCalibration(calibration, &configuration);
  configuration.Save(arguments.calibration);
  PrintSummary(result, arguments.calibration);
  if (arguments.json) {
    std::printf("%s\n", JsonObject()
                            .Number("TipAxisBaseX_mm", result.base_mm.x())
                            .Number("TipAxisBaseY_mm", result.base_mm.y())
                            .Number("TipAxisBaseZ_mm", result.base_mm.z())
                            .Number("TipAxisDirectionX", result.direction.x())
                            .Number("TipAxisDirectionY", result.direction.y())
                            .Number("TipAxisDirectionZ", result.direction.z())
                            .Number("ResidualRms_mm", result.residualRms_mm)
                            .Number("NormalTilt_deg", result.normalTilt_deg)
                            .Integer("Outliers", result.first.outliers + result.second.outliers)
                            .str()
                            .c_str());
  }
}

}  // namespace

void AddTipAxisCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<TipAxisArguments>();
  CLI::App* command = calibrate.add_subcommand(
      "tipaxis",
      "Calibrate the transducer tip axis (b, d in Tip coordinates) from a recording of the "
      "calibration cylinder turned twice round the tip, the second time flipped: frames with "
      "TipToEmTracker and CylinderToEmTracker, the turns separated by the pause to flip it.");
  command->add_option("RECORDING", arguments->recording, "PLUS sequence file (.igs.mha/.igs.nrrd)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--calibration", arguments->calibration,
                   "Calibration file (PLUS configuration XML): the axis is added, the rest kept")
      ->required();
  command->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  command
      ->add_option("--min-arc-deg", arguments->options.minArc_deg, "Least arc each turn must cover")
      ->capture_default_str();
  command
      ->add_option("--max-tilt-deg", arguments->options.maxNormalTilt_deg,
                   "Largest tilt of a circle's plane against the fitted axis")
      ->capture_default_str();
  command
      ->add_option("--outlier-sigmas", arguments->options.circleFit.outlierSigmas,
                   "Outlier threshold in robust standard deviations of the circle residuals")
      ->capture_default_str();
  command->callback([arguments] { RunTipAxis(*arguments); });
}

}  // namespace emtrust::cli
