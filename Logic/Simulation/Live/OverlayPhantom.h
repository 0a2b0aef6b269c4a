#pragma once

#include "Simulation/Render/UltrasoundPhantom.h"
#include "Simulation/World/World.h"

namespace emtrust::world {

// The phantom the B-scans show when the scenario scripts none: the paper's overlay phantom
// (section "Visualization of the Detected EMT Error"), straight wires through a water-filled
// cylinder, with a membrane under them, all fixed in the EmTracker frame where the B-scan is at
// the scenario's start. Three wires cross that image 20, 30 and 40 % deep at a quarter, half and
// three quarters of its width, each 35° off the image normal so that a sweep moves their spots;
// the membrane lies 80 % deep, facing the transducer. A freehand sweep thus shows them now and
// then, as a phantom on the table would.
UltrasoundPhantom OverlayPhantom(const World& world);

}  // namespace emtrust::world
