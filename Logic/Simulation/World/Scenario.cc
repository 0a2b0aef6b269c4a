#include "Simulation/World/Scenario.h"

#include "Core/Geometry/InputError.h"
#include "Simulation/World/CalibrationScenarios.h"
#include "Simulation/World/FreehandScenario.h"
#include "Simulation/World/RandomPosesScenario.h"
#include "Simulation/World/UltrasoundCalibrationScenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> names{"handeye-calibration", "tipaxis-calibration",
                                              "bending-calibration", "paper-protocol",
                                              "mild-protocol",       "freehand",
                                              "random-poses",        "ultrasound-calibration"};
  return names;
}

std::unique_ptr<Scenario> MakeScenario(const std::string& name, const WorldConfig& config,
                                       std::uint64_t seed, std::optional<double> duration_s) {
  if (duration_s && !(*duration_s > 0.0)) {
    throw InputError("--duration", "", "a positive number of seconds", std::to_string(*duration_s));
  }
  // The motion has its own generator, so that noise draws never shift it.
  Random motion = MakeRandom(seed, RandomStream::kMotion);
  if (name == "handeye-calibration") return MakeHandEyeScenario(config, motion, duration_s);
  if (name == "tipaxis-calibration") return MakeTipAxisScenario(config, motion, duration_s);
  if (name == "bending-calibration") return MakeBendingScenario(config, motion, duration_s);
  if (name == "paper-protocol") {
    return MakePaperProtocolScenario(config, motion, duration_s, PaperScaleMetal());
  }
  if (name == "mild-protocol") {
    return MakePaperProtocolScenario(config, motion, duration_s, MildMetal());
  }
  if (name == "freehand") return MakeFreehandScenario(config, motion, duration_s);
  if (name == "random-poses") return MakeRandomPosesScenario(config, motion, duration_s);
  if (name == "ultrasound-calibration") {
    return MakeUltrasoundCalibrationScenario(config, motion, duration_s);
  }
  std::string known;
  for (const std::string& n : ScenarioNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--scenario", "", "one of " + known, name);
}

}  // namespace emtrust::world
