#pragma once

#include <Eigen/Geometry>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// A rigid transform as a unit dual quaternion r + ε d, with r the rotation and d = ½ (0, t) r.
// (r, d) and (−r, −d) are the same transform; nothing here picks one of the two, so code that
// compares or combines dual quaternions must choose signs itself.
struct DualQuaternion {
  Eigen::Quaterniond real = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond dual = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);

  static DualQuaternion FromRigid(const Rigid3& transform);

  // Normalises the real part and reads t = 2 d r̄ (its vector part), so a slightly
  // inconsistent pair, as a least-squares solution gives, still yields a proper transform.
  Rigid3 ToRigid() const;

  // The same transform with the opposite sign.
  DualQuaternion operator-() const;
};

}  // namespace emtrust
