// emtrust_synthesize: the test-support generator of seeded synthetic recordings for the demo and
// the command-line tests. Writes, into --output-dir:
//   handeye.igs.mha   hand-eye calibration stations, no distortion
//   freehand.igs.mha  a freehand sweep with static and dynamic distortion and ground truth
//   truth.xml         the true ShaftToShaftBody and EmTrackerToEmBody of the synthetic setup
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/SyntheticSequence.h"

namespace {

struct Arguments {
  std::string outputDir = ".";
  unsigned long seed = 1;
  int stations = 20;
  double rotationRange_deg = 60.0;
  double duration_s = 60.0;
  double rate_Hz = 40.0;
};

void Synthesize(const Arguments& arguments) {
  using namespace emtrust;
  std::filesystem::create_directories(arguments.outputDir);
  testing::Random random(arguments.seed);
  const testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);

  const std::string handEye = arguments.outputDir + "/handeye.igs.mha";
  WriteSequence(handEye,
                testing::ToSequence(testing::MakeCalibrationFrames(
                    setup, random, arguments.stations, RadFromDeg(arguments.rotationRange_deg))));
  const std::string freehand = arguments.outputDir + "/freehand.igs.mha";
  WriteSequence(freehand, testing::ToSequence(testing::MakeFreehandFrames(
                              setup, random, arguments.duration_s, arguments.rate_Hz)));

  EMTrustCalibration truth;
  truth.shaftToShaftBody = setup.shaftToShaftBody;
  truth.emTrackerToEmBody = setup.emTrackerToEmBody;
  PlusConfiguration configuration;
  WriteCalibration(truth, &configuration);
  const std::string truthPath = arguments.outputDir + "/truth.xml";
  configuration.Save(truthPath);
  std::fprintf(stderr, "emtrust_synthesize: wrote %s, %s, %s\n", handEye.c_str(), freehand.c_str(),
               truthPath.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Seeded synthetic magneto-optic recordings for tests and the demo",
               "emtrust_synthesize"};
  Arguments arguments;
  app.add_option("--output-dir", arguments.outputDir, "Folder for the files")
      ->capture_default_str();
  app.add_option("--seed", arguments.seed, "Random seed")->capture_default_str();
  app.add_option("--stations", arguments.stations, "Hand-eye stations")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--rotation-range", arguments.rotationRange_deg,
                 "Largest station rotation from the reference orientation, degrees (180: any)")
      ->capture_default_str();
  app.add_option("--duration", arguments.duration_s, "Freehand recording length, seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--rate", arguments.rate_Hz, "Freehand frame rate, Hz")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
    Synthesize(arguments);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "emtrust_synthesize: %s\n", error.what());
    return 1;
  }
  return 0;
}
