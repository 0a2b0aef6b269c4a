#include "Core/Calibration/DualQuaternion.h"

namespace emtrust {
namespace {

Eigen::Quaterniond Scaled(const Eigen::Quaterniond& q, double factor) {
  return Eigen::Quaterniond(factor * q.coeffs());
}

Eigen::Quaterniond Pure(const Eigen::Vector3d& vector) {
  return Eigen::Quaterniond(0.0, vector.x(), vector.y(), vector.z());
}

}  // namespace

DualQuaternion DualQuaternion::FromRigid(const Rigid3& transform) {
  DualQuaternion result;
  result.real = Eigen::Quaterniond(transform.linear()).normalized();
  result.dual = Scaled(Pure(transform.translation()) * result.real, 0.5);
  return result;
}

Rigid3 DualQuaternion::ToRigid() const {
  const double norm = real.norm();
  const Eigen::Quaterniond unitReal = Scaled(real, 1.0 / norm);
  const Eigen::Quaterniond translation = Scaled(dual, 2.0 / norm) * unitReal.conjugate();
  return MakeRigid(unitReal, translation.vec());
}

DualQuaternion DualQuaternion::operator-() const {
  DualQuaternion result;
  result.real = Scaled(real, -1.0);
  result.dual = Scaled(dual, -1.0);
  return result;
}

}  // namespace emtrust
