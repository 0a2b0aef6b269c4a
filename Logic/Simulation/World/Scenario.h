#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Simulation/Render/UltrasoundPhantom.h"
#include "Simulation/World/SceneState.h"
#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// A scripted session: where everything is at each instant of true time. Deterministic: the
// motion is drawn once, from the seed, when the scenario is made.
class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual SceneState At(double time_s) const = 0;
  virtual double duration_s() const = 0;
  // What the B-scans image, fixed in the EmTracker frame, when the session scripts it (a
  // calibration phantom); empty when the renderer may place a phantom of its own.
  virtual UltrasoundPhantom PhantomInEmTracker() const { return {}; }
};

// "handeye-calibration", "tipaxis-calibration", "bending-calibration", "paper-protocol",
// "mild-protocol", "freehand", "random-poses", "ultrasound-calibration".
const std::vector<std::string>& ScenarioNames();

// The scenario called `name`; `duration_s` stretches or shrinks a scripted one to that length
// and sets the freehand one's. Throws InputError for an unknown name or a duration ≤ 0.
std::unique_ptr<Scenario> MakeScenario(const std::string& name, const WorldConfig& config,
                                       std::uint64_t seed,
                                       std::optional<double> duration_s = std::nullopt);

}  // namespace emtrust::world
