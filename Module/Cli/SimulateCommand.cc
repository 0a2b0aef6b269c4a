// emtrust simulate --scenario NAME [--seed N] [--duration S] [--config FILE]
//                  --output REC.igs.mha [--truth-calibration TRUE.xml]
//                  [--no-images] [--no-bscans] [--video-size WxH]
//                  [--tip-shape arc|hinge|two-sections] [--tip-slack DEG]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Progress.h"
#include "Simulation/Live/ImageRecordings.h"
#include "Simulation/World/TrackingSequence.h"
#include "Simulation/World/TrueCalibration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust::cli {
namespace {

struct SimulateArguments {
  std::string scenario;
  std::uint64_t seed = 1;
  std::optional<double> duration_s;
  std::string config = EMTRUST_SIMULATOR_CONFIG;
  std::string output;
  std::string truthCalibration;
  double falseAlarmRate = 0.01;
  bool noImages = false;
  bool noBScans = false;
  std::string videoSize;
  std::string tipShape;
  std::optional<double> tipSlack_deg;
};

// The device set's transducer with the command line's tip shape and slack, where given.
void OverrideTip(const SimulateArguments& arguments, world::TransducerGeometry* transducer) {
  if (!arguments.tipShape.empty() && !world::ParseTipShape(arguments.tipShape, &transducer->shape))
    throw InputError("--tip-shape", "", "arc, hinge or two-sections", arguments.tipShape);
  if (arguments.tipSlack_deg) transducer->slack_deg = *arguments.tipSlack_deg;
}

// "WxH" with both at least 16 pixels; nullopt when not given.
std::optional<world::VideoSize> ParseVideoSize(const std::string& text) {
  if (text.empty()) return std::nullopt;
  int width = 0;
  int height = 0;
  char end = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &end) != 2 || width < 16 ||
      height < 16) {
    throw InputError("--video-size", "", "WIDTHxHEIGHT in pixels, each at least 16", text);
  }
  return world::VideoSize{width, height};
}

void WriteImages(const SimulateArguments& arguments, const world::World& simulated,
                 const world::TrackingRecord& record) {
  using namespace world;
  const ScenarioImages images = ImagesOf(arguments.scenario);
  if (arguments.noImages || !(images.ultrasound || images.laparoscope)) return;
  const WorldImaging imaging(simulated, arguments.seed, ParseVideoSize(arguments.videoSize));
  auto write = [&](const char* suffix, auto writer) {
    const std::string path = CompanionPath(arguments.output, suffix);
    // Rendering takes a while: report from a few hundred frames on.
    std::optional<Progress> progress;
    const std::size_t frames = writer(path, simulated, imaging, record, arguments.seed,
                                      [&](std::size_t done, std::size_t total) {
                                        if (!progress) progress.emplace(path, total, 300);
                                        progress->Update(done);
                                      });
    std::fprintf(stderr, "emtrust simulate: %zu %s frames in %s\n", frames, suffix, path.c_str());
  };
  if (images.ultrasound && !arguments.noBScans) write("Ultrasound", WriteUltrasoundRecording);
  if (images.laparoscope) write("Laparoscope", WriteLaparoscopeRecording);
}

void RunSimulate(const SimulateArguments& arguments) {
  using namespace world;
  WorldConfig config = ReadWorldConfig(PlusConfiguration::Load(arguments.config));
  OverrideTip(arguments, &config.transducer);
  const World simulated(
      config, MakeScenario(arguments.scenario, config, arguments.seed, arguments.duration_s));
  const TrackingRecord record = SimulateTracking(simulated, arguments.seed);
  const Sequence sequence = ToSequence(record);
  WriteSequence(arguments.output, sequence);
  std::fprintf(stderr,
               "emtrust simulate: %s, seed %llu: %.1f s, %zu optical and %zu EM samples, %zu "
               "frames in %s\n",
               arguments.scenario.c_str(), static_cast<unsigned long long>(arguments.seed),
               simulated.duration_s(), record.optical.size(), record.em.size(),
               sequence.frameCount(), arguments.output.c_str());
  WriteImages(arguments, simulated, record);
  if (arguments.truthCalibration.empty()) return;
  PlusConfiguration truth;
  WriteTrueCalibration(config, arguments.falseAlarmRate, &truth);
  truth.Save(arguments.truthCalibration);
  std::fprintf(stderr, "emtrust simulate: true calibration in %s\n",
               arguments.truthCalibration.c_str());
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto arguments = std::make_shared<SimulateArguments>();
  CLI::App* simulate = app.add_subcommand(
      "simulate",
      "Simulate the magneto-optic setup (optical and EM trackers, field distortion by a plate "
      "and a steel rod, flexible tip, laparoscope) through a scenario and write a tracker-only "
      "PLUS recording with ground truth; where the scenario images something, also the "
      "B-scans (REC_Ultrasound.igs.mha) and the laparoscope video (REC_Laparoscope.igs.mha) "
      "as tracked image recordings with ground truth.");
  simulate
      ->add_option(
          "--scenario", arguments->scenario,
          "handeye-calibration, tipaxis-calibration, bending-calibration, ultrasound-calibration, "
          "paper-protocol (the paper's error population), mild-protocol (the same with the "
          "metal farther away), freehand or random-poses (400 unrelated poses, bendings and metal "
          "placements, 0.14 s each, with an unrecorded jump between: a gap before every one)")
      ->required();
  simulate->add_option("--seed", arguments->seed, "Seed of the noise and the motion")
      ->capture_default_str();
  simulate->add_option("--duration", arguments->duration_s,
                       "Length in seconds (freehand: default 60; the scripted scenarios are "
                       "stretched or shrunk to it)");
  simulate
      ->add_option("--config", arguments->config,
                   "PLUS device-set file with a Device of Type=\"EMTrustSimulator\"")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  simulate->add_option("--output", arguments->output, "REC.igs.mha or REC.igs.nrrd")->required();
  simulate->add_option("--truth-calibration", arguments->truthCalibration,
                       "Also write every true calibration of the setup to this PLUS "
                       "configuration file");
  simulate
      ->add_option("--false-alarm-rate", arguments->falseAlarmRate,
                   "Share of pure-noise samples above the true calibration's distrust threshold")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 0.5));
  simulate->add_flag("--no-images", arguments->noImages,
                     "Write the tracking recording only, no B-scans or video");
  simulate->add_flag("--no-bscans", arguments->noBScans,
                     "Write the laparoscope video but not the B-scans (REC_Ultrasound.igs.mha)");
  simulate->add_option("--video-size", arguments->videoSize,
                       "Laparoscope frame size WIDTHxHEIGHT (default: the config's camera, "
                       "720x576); the same lens, resampled");
  simulate->add_option("--tip-shape", arguments->tipShape,
                       "How the flexible tip bends, overriding the config's Transducer Shape: arc "
                       "(one constant-curvature arc, the bending model's own), hinge (a point "
                       "joint) or two-sections (two arcs of different curvature)");
  simulate
      ->add_option("--tip-slack", arguments->tipSlack_deg,
                   "Cable slack in degrees: the tip lags the steering wheels by up to this, "
                   "behind their direction of travel (overrides the config's SlackDeg)")
      ->check(CLI::Range(0.0, 20.0));
  simulate->callback([arguments] { RunSimulate(*arguments); });
}

}  // namespace emtrust::cli
