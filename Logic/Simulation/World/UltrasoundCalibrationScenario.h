#pragma once

#include <memory>
#include <optional>

#include "Simulation/World/Scenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// Single-wall ultrasound calibration (the paper's nylon membrane, after Langø): the straight
// transducer held still at 40 poses over a planar membrane fixed in the EmTracker frame, no
// metal. Each pose looks down at the membrane, tilted up to ±30° out of the image plane and up
// to ±20° in it (so the line stays within ±25° of horizontal), turned freely about the
// membrane's normal, with the line at 30–70 % of the image depth (phase "calibration"). Then
// 20 poses that put a bead beside the membrane in each of five regions of the image (centre and
// the four quadrants, four poses each) for the accuracy check (phase "check"). Every pose is
// held 0.5 s; the 0.5 s moves between them are not recorded. The membrane and the bead are the
// scenario's PhantomInEmTracker.
std::unique_ptr<Scenario> MakeUltrasoundCalibrationScenario(const WorldConfig& config,
                                                            Random& random,
                                                            std::optional<double> duration_s);

}  // namespace emtrust::world
