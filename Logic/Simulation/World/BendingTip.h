#pragma once

#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// The two steering angles of the flexible tip (radians): `a` bends it towards BendBase +x,
// `b` towards +y. Together they bend the section by hypot(a, b) in the plane at atan2(b, a).
struct Steering {
  double a_rad = 0.0;
  double b_rad = 0.0;
};

// BendEndToBendBase of a constant-curvature bending section of arc length `length_mm`: the
// section's axis is a circular arc tangent to z at the base, turning by the total bend angle
// θ; its end lies at (L/θ)(1 − cos θ, 0, sin θ) in the bending plane, turned by θ about the
// plane's normal. Smooth through θ = 0 (series there), where it is a translation by L along z.
Rigid3 BendEndToBendBase(const Steering& steering, double length_mm);

// TipToShaft = ShaftToBendBase⁻¹ · BendEndToBendBase · TipToBendEnd.
Rigid3 TipToShaft(const TransducerGeometry& transducer, const Steering& steering);

// The rigid tip's axis in Tip coordinates, as the tip axis calibration estimates it: `base_mm`
// is the axis point closest to the Tip origin, `direction` points towards the tip's end.
struct TipAxis {
  Eigen::Vector3d base_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};
TipAxis TrueTipAxis(const TransducerGeometry& transducer);

// Steering clamped to ±maxBend_deg per angle.
Steering Clamped(const TransducerGeometry& transducer, const Steering& steering);

}  // namespace emtrust::world
