#pragma once

#include <vector>

#include "Core/Calibration/HandEyeStation.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {

// Stations for the hand-eye tests that SyntheticSetup::Stations does not make.

// Noise-free stations of which `halfTurns` are rotated by `halfTurn_deg` from the first about
// random axes (so those motions are near 180°), the rest at random orientations.
std::vector<HandEyeStation> StationsWithHalfTurns(Random& random, const SyntheticSetup& setup,
                                                  int count, int halfTurns, double halfTurn_deg);

// Stations whose sensor rotates only about one fixed axis, so every motion's axis is parallel.
std::vector<HandEyeStation> StationsAboutOneAxis(Random& random, const SyntheticSetup& setup,
                                                 int count, bool noiseFree);

// Stations whose transmitter body did not stand still: each station's true EmBodyToTracker is
// the setup's moved by a Gaussian error of the given RMS (as if the table were bumped between
// every two stations), noisy unless `noiseFree`.
std::vector<HandEyeStation> StationsWithMovingTransmitter(Random& random,
                                                          const SyntheticSetup& setup, int count,
                                                          double maxRotation_rad, double shift_mm,
                                                          double tilt_deg, bool noiseFree);

}  // namespace emtrust::testing
