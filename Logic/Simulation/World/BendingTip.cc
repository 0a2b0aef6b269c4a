#include "Simulation/World/BendingTip.h"

#include <algorithm>
#include <cmath>

#include "Core/Geometry/BendingModel.h"

namespace emtrust::world {
Rigid3 BendEndToBendBase(const Steering& steering, double length_mm) {
  // The arc of the bending model the calibration fits (Core/Calibration/BendingModel): the
  // simulated tip is one such section.
  return emtrust::BendEndToBendBase(Bending{steering.a_rad, steering.b_rad}, length_mm);
}

Rigid3 BendingSectionEnd(const TransducerGeometry& transducer, const Steering& steering) {
  const double length_mm = transducer.bendLength_mm;
  switch (transducer.shape) {
    case TipShape::kHinge: {
      Rigid3 half = Rigid3::Identity();
      half.translation().z() = 0.5 * length_mm;
      return half * BendEndToBendBase(steering, 0.0) * half;
    }
    case TipShape::kTwoSections: {
      const double share = transducer.proximalBendShare;
      const double fraction = transducer.proximalLengthFraction;
      const Steering proximal{share * steering.a_rad, share * steering.b_rad};
      const Steering distal{(1.0 - share) * steering.a_rad, (1.0 - share) * steering.b_rad};
      return BendEndToBendBase(proximal, fraction * length_mm) *
             BendEndToBendBase(distal, (1.0 - fraction) * length_mm);
    }
    case TipShape::kArc:
      break;
  }
  return BendEndToBendBase(steering, length_mm);
}

Rigid3 TipToShaft(const TransducerGeometry& transducer, const Steering& steering) {
  return transducer.shaftToBendBase.inverse() * BendingSectionEnd(transducer, steering) *
         transducer.tipToBendEnd;
}

SteeringTravel TravelAt(double aRate_rad_s, double bRate_rad_s) {
  const double full_rad_s = RadFromDeg(5.0);
  return {std::tanh(aRate_rad_s / full_rad_s), std::tanh(bRate_rad_s / full_rad_s)};
}

SteeringTravel TravelOfMove(const Steering& from, const Steering& to,
                            const SteeringTravel& before) {
  auto sense = [](double delta, double kept) {
    return delta > 0.0 ? 1.0 : delta < 0.0 ? -1.0 : kept;
  };
  return {sense(to.a_rad - from.a_rad, before.a), sense(to.b_rad - from.b_rad, before.b)};
}

Steering TipSteering(const TransducerGeometry& transducer, const Steering& wheels,
                     const SteeringTravel& travel) {
  const double slack_rad = RadFromDeg(transducer.slack_deg);
  return Clamped(transducer, Steering{wheels.a_rad - slack_rad * std::clamp(travel.a, -1.0, 1.0),
                                      wheels.b_rad - slack_rad * std::clamp(travel.b, -1.0, 1.0)});
}

TipAxis TrueTipAxis(const TransducerGeometry& transducer) {
  const Rigid3 bendEndToTip = transducer.tipToBendEnd.inverse();
  TipAxis axis;
  axis.direction = bendEndToTip.linear().col(2);
  const Eigen::Vector3d origin = bendEndToTip.translation();
  axis.base_mm = origin - axis.direction * axis.direction.dot(origin);
  return axis;
}

Steering Clamped(const TransducerGeometry& transducer, const Steering& steering) {
  const double limit = RadFromDeg(transducer.maxBend_deg);
  return Steering{std::clamp(steering.a_rad, -limit, limit),
                  std::clamp(steering.b_rad, -limit, limit)};
}

}  // namespace emtrust::world
