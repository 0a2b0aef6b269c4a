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

Rigid3 TipToShaft(const TransducerGeometry& transducer, const Steering& steering) {
  return transducer.shaftToBendBase.inverse() *
         BendEndToBendBase(steering, transducer.bendLength_mm) * transducer.tipToBendEnd;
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
