#pragma once

#include <memory>
#include <optional>

#include "Simulation/World/Scenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// Unrelated poses, one after another: what an estimator meets after a gap, an occluded shaft
// body, a dropped tip sample, a fast turn of a wheel or a replay of part of a recording, and
// never in a smooth sweep. Each station puts the transducer anywhere in the volume turned up
// to 45°, bends the tip anywhere within ±60° in both angles, and has no metal, the plate raised
// 0–80 mm, or a rod 12–30 mm from a point up to 25 mm either side of the sensors' midpoint (a
// third each, the paper protocol's metal); it is held 0.14 s, of which about four EM samples are
// recorded, and the 0.12 s jump to the next is not: consecutive samples across it are unrelated.
// 400 stations (104 s, 38 of them recorded) unless `duration_s` asks for as many as fill it.
std::unique_ptr<Scenario> MakeRandomPosesScenario(const WorldConfig& config, Random& random,
                                                  std::optional<double> duration_s);

}  // namespace emtrust::world
