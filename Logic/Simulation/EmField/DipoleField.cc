#include "Simulation/EmField/DipoleField.h"

#include <cmath>

namespace emtrust {

Eigen::Matrix3d DipoleKernel(const Eigen::Vector3d& offset_mm) {
  const double r2 = offset_mm.squaredNorm();
  const double inverseR3 = 1.0 / (r2 * std::sqrt(r2));
  // (3 r̂ r̂ᵀ − I) / |r|³ written with r itself: 3 r rᵀ / |r|⁵ − I / |r|³.
  return (3.0 / r2) * inverseR3 * (offset_mm * offset_mm.transpose()) -
         inverseR3 * Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d DipoleFieldJacobian(const Eigen::Vector3d& moment,
                                    const Eigen::Vector3d& offset_mm) {
  const double r2 = offset_mm.squaredNorm();
  const double inverseR5 = 1.0 / (r2 * r2 * std::sqrt(r2));
  const double mDotR = moment.dot(offset_mm);
  const Eigen::Matrix3d rmT = offset_mm * moment.transpose();
  return 3.0 * inverseR5 *
         (rmT + rmT.transpose() + mDotR * Eigen::Matrix3d::Identity() -
          (5.0 * mDotR / r2) * (offset_mm * offset_mm.transpose()));
}

}  // namespace emtrust
