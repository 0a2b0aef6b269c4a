#include "Core/Geometry/RigidTransform.h"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "Core/Geometry/InputError.h"

namespace emtrust {

RigidCheck CheckRigid(const Eigen::Matrix4d& matrix, const RigidTolerance& tolerance) {
  RigidCheck check;
  if (!matrix.allFinite()) {
    check.status = RigidStatus::kNonFinite;
    return check;
  }
  const Eigen::RowVector4d bottom = matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1);
  check.bottomRowError = bottom.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d r = matrix.topLeftCorner<3, 3>();
  check.orthonormalityError = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  check.determinant = r.determinant();
  if (check.bottomRowError > tolerance.maxBottomRowError) {
    check.status = RigidStatus::kBadBottomRow;
  } else if (check.determinant < 0.0) {
    check.status = RigidStatus::kReflection;
  } else if (check.orthonormalityError > tolerance.maxOrthonormalityError) {
    check.status = RigidStatus::kNotOrthonormal;
  }
  return check;
}

std::string Describe(const RigidCheck& check, const RigidTolerance& tolerance) {
  std::ostringstream text;
  switch (check.status) {
    case RigidStatus::kOk:
      text << "rigid (‖RᵀR − I‖ = " << check.orthonormalityError << ")";
      break;
    case RigidStatus::kNonFinite:
      text << "matrix contains NaN or Inf";
      break;
    case RigidStatus::kBadBottomRow:
      text << "last row is not (0 0 0 1) (largest deviation " << check.bottomRowError
           << ", tolerance " << tolerance.maxBottomRowError << ")";
      break;
    case RigidStatus::kNotOrthonormal:
      text << "rotation block is not orthonormal (‖RᵀR − I‖ = " << check.orthonormalityError
           << ", tolerance " << tolerance.maxOrthonormalityError << ")";
      break;
    case RigidStatus::kReflection:
      text << "rotation block is a reflection (determinant " << check.determinant << ")";
      break;
  }
  return text.str();
}

Rigid3 Orthonormalized(const Eigen::Matrix4d& matrix) {
  // Polar decomposition: the rotation nearest in the Frobenius norm is U Vᵀ, with the sign of
  // the last singular vector fixed so that the result is a proper rotation.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix.topLeftCorner<3, 3>(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if ((u * svd.matrixV().transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  Rigid3 rigid = Rigid3::Identity();
  rigid.linear() = u * svd.matrixV().transpose();
  rigid.translation() = matrix.topRightCorner<3, 1>();
  return rigid;
}

bool TryMakeRigid(const Eigen::Matrix4d& matrix, const RigidTolerance& tolerance, Rigid3* rigid,
                  RigidCheck* check) noexcept {
  const RigidCheck found = CheckRigid(matrix, tolerance);
  if (check != nullptr) *check = found;
  if (!found.ok()) return false;
  *rigid = Orthonormalized(matrix);
  return true;
}

Rigid3 MakeRigid(const Eigen::Matrix4d& matrix, std::string_view source,
                 const RigidTolerance& tolerance, RigidCheck* check) {
  Rigid3 rigid;
  RigidCheck found;
  if (!TryMakeRigid(matrix, tolerance, &rigid, &found)) {
    throw InputError(std::string(source) + ": expected a rigid transform, got a matrix whose " +
                     Describe(found, tolerance));
  }
  if (check != nullptr) *check = found;
  return rigid;
}

double RotationAngle(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d skew(rotation(2, 1) - rotation(1, 2), rotation(0, 2) - rotation(2, 0),
                             rotation(1, 0) - rotation(0, 1));
  // ‖skew‖ = 2 sin θ and trace − 1 = 2 cos θ; both are exact to rounding at every angle.
  return std::atan2(skew.norm(), rotation.trace() - 1.0);
}

Rigid3 Interpolate(const Rigid3& from, const Rigid3& to, double fraction) {
  const Eigen::Quaterniond qFrom(from.linear());
  const Eigen::Quaterniond qTo(to.linear());
  // Eigen's slerp already takes the shorter arc (it flips qTo when qFrom·qTo < 0).
  Rigid3 result = Rigid3::Identity();
  result.linear() = qFrom.slerp(fraction, qTo).normalized().toRotationMatrix();
  result.translation() = (1.0 - fraction) * from.translation() + fraction * to.translation();
  return result;
}

Rigid3 MakeRigid(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation) {
  Rigid3 rigid = Rigid3::Identity();
  rigid.linear() = rotation.normalized().toRotationMatrix();
  rigid.translation() = translation;
  return rigid;
}

}  // namespace emtrust
