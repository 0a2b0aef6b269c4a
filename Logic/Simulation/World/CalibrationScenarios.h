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

// Bending calibration: the transducer held still in a clean field, both steering wheels turned
// through ±70° on a Lissajous path for 30 s (emtrust calibrate bending).
std::unique_ptr<Scenario> MakeBendingScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s);

// Where the paper's evaluation puts the metal. The plate lies under the working volume where the
// configuration has it, raised towards it by `plateRaise_mm` (the paper's plate lay on the table
// under the transducer); each rod passes `rodMin_mm`–`rodMax_mm` from a point of the shaft's axis
// `rodAlongMin_mm`–`rodAlongMax_mm` beyond the sensors' midpoint (negative: towards the shaft
// sensor), so that it comes near the tip, the shaft sensor or both.
struct ProtocolMetal {
  double plateRaise_mm = 0.0;
  double rodMin_mm = 25.0;
  double rodMax_mm = 70.0;
  double rodAlongMin_mm = 0.0;
  double rodAlongMax_mm = 0.0;
};

// The paper's population of errors (Feuerstein 2008, Table 3: distorted overlay errors of
// 10.03 mm mean, 39.84 mm maximum): over seeds 1–5 the distorted samples' raw tip error has a
// mean of 8.7–11.0 mm, 28–40 % of them above 10 mm and a maximum of 46–101 mm (README.md).
ProtocolMetal PaperScaleMetal();
// Rods 25–70 mm from the sensors' midpoint, the plate where configured: raw tip errors of
// 2.4–3.1 mm mean on the distorted samples (the scenario paper-protocol was before).
ProtocolMetal MildMetal();

// The paper's evaluation: the transducer fixed in 6 poses, the laparoscope looking at the tip
// from 5 poses (50–100 mm) for each, and at each of these undistorted, with the plate, and with
// the rod in 5 placements at varied angles (`metal`): 210 stations of 0.5 s.
std::unique_ptr<Scenario> MakePaperProtocolScenario(const WorldConfig& config, Random& random,
                                                    std::optional<double> duration_s,
                                                    const ProtocolMetal& metal);

}  // namespace emtrust::world
