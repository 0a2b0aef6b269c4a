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

// BendEndToBendBase of the transducer's own section (TransducerGeometry::shape): the arc above,
// a hinge halfway along it, or two arcs of different curvature one after the other.
Rigid3 BendingSectionEnd(const TransducerGeometry& transducer, const Steering& steering);

// TipToShaft = ShaftToBendBase⁻¹ · BendingSectionEnd · TipToBendEnd.
Rigid3 TipToShaft(const TransducerGeometry& transducer, const Steering& steering);

// The direction each steering wheel last turned: −1 (towards negative angles) … 1, 0 before
// it has moved.
struct SteeringTravel {
  double a = 0.0;
  double b = 0.0;
};

// Travel of wheels turning at these rates (rad/s): full at 5°/s and faster, smooth through a
// turnaround, as a hand's turn of a wheel takes up the slack.
SteeringTravel TravelAt(double aRate_rad_s, double bRate_rad_s);
// Travel of a move from `from` to `to`: each wheel's sense, or `before` for one that stays.
SteeringTravel TravelOfMove(const Steering& from, const Steering& to, const SteeringTravel& before);

// The tip's own bending when the wheels are at `wheels` and last turned as `travel`: cable
// slack holds it back by up to slack_deg, within ±maxBend_deg.
Steering TipSteering(const TransducerGeometry& transducer, const Steering& wheels,
                     const SteeringTravel& travel);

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
