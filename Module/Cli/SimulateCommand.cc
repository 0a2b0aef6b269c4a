// emtrust simulate --scenario NAME [--seed N] [--duration S] [--config FILE]
//                  --output REC.igs.mha [--truth-calibration TRUE.xml]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "Commands.h"
#include "IO/Sequence/SequenceWriter.h"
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
};

void RunSimulate(const SimulateArguments& arguments) {
  using namespace world;
  const WorldConfig config = ReadWorldConfig(PlusConfiguration::Load(arguments.config));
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
      "PLUS recording with ground truth.");
  simulate
      ->add_option("--scenario", arguments->scenario,
                   "handeye-calibration, tipaxis-calibration, paper-protocol or freehand")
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
  simulate->callback([arguments] { RunSimulate(*arguments); });
}

}  // namespace emtrust::cli
