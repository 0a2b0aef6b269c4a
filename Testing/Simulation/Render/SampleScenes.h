#pragma once

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/Render/LaparoscopeScene.h"
#include "Simulation/Render/UltrasoundPhantom.h"

namespace emtrust::testing {

// The transducer tip entering from the right towards the image centre, ~85–100 mm from the
// lens, its base outside the view.
ToolCylinder SampleTip();

// A pencil from the top left, behind the tip where they cross (paper figure 2).
ToolCylinder SamplePencil();

// The tip body's reference marker 17 mm beside the tip, ~90 mm from the lens, clear of both
// tools' outlines.
MarkerSphere SampleMarker();

// The tip, the pencil and the marker.
LaparoscopeScene SampleLaparoscopeScene();

// A water tank in the Phantom frame, which at the identity pose is the Image frame of a
// 64 × 48 mm B-scan: a bottom 38 mm deep, five wires along the elevation 12–24 mm deep and
// two beads in the plane z = 0.
UltrasoundPhantom SampleWaterTank();

// The probe tilted by `tilt_deg` about the elevation axis (the bottom's line slopes) and by
// 8° about the lateral axis (the wires cross the image obliquely), `lift_mm` higher.
Rigid3 SampleImageToPhantom(double tilt_deg, double lift_mm);

}  // namespace emtrust::testing
