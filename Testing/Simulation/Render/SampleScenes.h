#pragma once

#include "Simulation/Render/LaparoscopeScene.h"

namespace emtrust::testing {

// The transducer tip entering from the right towards the image centre, ~85–100 mm from the
// lens, its base outside the view.
ToolCylinder SampleTip();

// A pencil from the top left, behind the tip where they cross (paper figure 2).
ToolCylinder SamplePencil();

LaparoscopeScene SampleLaparoscopeScene();

}  // namespace emtrust::testing
