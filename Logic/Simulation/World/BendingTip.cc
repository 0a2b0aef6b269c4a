#include "Simulation/World/BendingTip.h"

#include <algorithm>
#include <cmath>

namespace emtrust::world {
namespace {

// (1 − cos θ)/θ and sin θ/θ, by their series below 1e-4 rad where the quotients lose digits.
void ArcFactors(double theta, double* versineOverTheta, double* sineOverTheta) {
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    *versineOverTheta = theta / 2.0 - theta * t2 / 24.0;
    *sineOverTheta = 1.0 - t2 / 6.0;
    return;
  }
  *versineOverTheta = (1.0 - std::cos(theta)) / theta;
  *sineOverTheta = std::sin(theta) / theta;
}

}  // namespace

Rigid3 BendEndToBendBase(const Steering& steering, double length_mm) {
  const double theta = std::hypot(steering.a_rad, steering.b_rad);
  const double phi = theta > 0.0 ? std::atan2(steering.b_rad, steering.a_rad) : 0.0;
  double versine = 0.0;
  double sine = 0.0;
  ArcFactors(theta, &versine, &sine);
  const Eigen::Matrix3d plane = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Rigid3 end = Rigid3::Identity();
  end.linear() = plane * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                 plane.transpose();
  end.translation() = plane * Eigen::Vector3d(length_mm * versine, 0.0, length_mm * sine);
  return end;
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
