#pragma once

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipModelFit.h"
#include "Support/RandomPoses.h"

namespace emtrust::testing {

// A bending model shaped like the simulator's transducer (sensors on the surface, 10 mm before
// and 8 mm after the section), its mounts turned by seeded random rotations so that no axis is
// special; `length_mm` 0 is a hinge. Range ±70° in both bendings; noise 2 mm / 0.7°.
TipModelFitSettings SampleTipModel(double length_mm, unsigned seed = 5);

// A bending uniform within ±limit_deg in both parameters.
Bending RandomBending(Random& random, double limit_deg = 68.0);

// A sample whose optical chain and redundancy were computed, as DistrustMonitor leaves it: state
// OK, the tip and both shaft poses given.
SampleResult TipSample(const Rigid3& shaftOptical, const Rigid3& shaftEm, const Rigid3& tipEm,
                       double time_s);

// The χ² the fit reports for `bending` itself (no step taken).
double ChiSquareAt(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                   const Rigid3& tipToTracker, const Bending& bending);

}  // namespace emtrust::testing
