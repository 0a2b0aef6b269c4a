#pragma once

#include <memory>
#include <optional>

#include "Simulation/World/Scenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// Hand-eye co-calibration: the straight transducer held still at 24 stations over the volume,
// turned up to 60° from the reference about random (so distinct) axes, no metal; each station
// is recorded for 0.5 s, the 1 s moves between them are not.
std::unique_ptr<Scenario> MakeHandEyeScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s);

// Transducer tip axis calibration: the transducer held still, a calibration cylinder with an
// extra EM sensor turned twice round the rigid tip, the second turn with the cylinder flipped
// end for end, 4 s per turn with a 1 s pause (not recorded) to flip it.
std::unique_ptr<Scenario> MakeTipAxisScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s);

// The paper's evaluation: the transducer fixed in 6 poses, the laparoscope looking at the tip
// from 5 poses (50–100 mm) for each, and at each of these undistorted, with the plate, and with
// the rod in 5 placements (25–70 mm from the sensors, at varied angles): 210 stations of 0.5 s.
std::unique_ptr<Scenario> MakePaperProtocolScenario(const WorldConfig& config, Random& random,
                                                    std::optional<double> duration_s);

}  // namespace emtrust::world
