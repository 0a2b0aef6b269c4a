#pragma once

#include <memory>
#include <optional>

#include "Simulation/World/Scenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// A continuous freehand session (default 60 s): the transducer sweeps through the working
// volume with the tip steering up to ±60°/±40°, the laparoscope follows the tip at 60–100 mm
// with the telescope turning; the plate lies under the volume in the second half of every 40 s,
// the rod comes within 25 mm of the sensors and leaves again every 12 s (a new angle each
// time); the shaft body, the laparoscope and the tip body are each hidden for a moment every
// few seconds. Phases and angles are drawn from the seed.
std::unique_ptr<Scenario> MakeFreehandScenario(const WorldConfig& config, Random& random,
                                               std::optional<double> duration_s);

}  // namespace emtrust::world
