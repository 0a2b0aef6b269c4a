#pragma once

#include <Eigen/Geometry>
#include <string>
#include <string_view>

namespace emtrust {

// A proper rigid transform in millimetres. Names follow PLUS: `shaftToTracker` maps points
// from the Shaft frame to the Tracker frame, and composition reads right to left:
// shaftBodyToTracker * shaftToShaftBody == shaftToTracker.
using Rigid3 = Eigen::Isometry3d;

// How strict to be when a measured 4x4 matrix is taken as a rigid transform. Tracker output
// and files carry a few significant digits, so a small deviation from orthonormality is
// normal and is removed; a larger one means a scaled, sheared or corrupt matrix.
struct RigidTolerance {
  double maxOrthonormalityError = 1e-3;  // ‖RᵀR − I‖ (Frobenius) of the upper-left 3x3
  double maxBottomRowError = 1e-6;       // |last row − (0 0 0 1)|, elementwise
};

enum class RigidStatus { kOk, kNonFinite, kBadBottomRow, kNotOrthonormal, kReflection };

// What was found when checking a 4x4 matrix for rigidity.
struct RigidCheck {
  RigidStatus status = RigidStatus::kOk;
  double orthonormalityError = 0.0;  // ‖RᵀR − I‖ (Frobenius) of the input
  double bottomRowError = 0.0;       // largest |last row − (0 0 0 1)| element
  double determinant = 1.0;          // of the input's rotation block
  bool ok() const { return status == RigidStatus::kOk; }
};

// Human-readable reason for a failed check, e.g. "rotation block is not orthonormal
// (‖RᵀR − I‖ = 0.2, tolerance 0.001)".
std::string Describe(const RigidCheck& check, const RigidTolerance& tolerance);

RigidCheck CheckRigid(const Eigen::Matrix4d& matrix, const RigidTolerance& tolerance = {});

// The rigid transform nearest to `matrix` (rotation block projected onto SO(3) by SVD,
// translation kept). The caller must have checked that the matrix is finite and not a reflection.
Rigid3 Orthonormalized(const Eigen::Matrix4d& matrix);

// Checks and orthonormalises without throwing; returns false (and `*check` says why) when the
// matrix is not close to rigid. For per-sample paths: allocates nothing.
bool TryMakeRigid(const Eigen::Matrix4d& matrix, const RigidTolerance& tolerance, Rigid3* rigid,
                  RigidCheck* check) noexcept;

// As TryMakeRigid, but throws InputError naming `source` (e.g. "rec.igs.mha: frame 12:
// ProbeToTrackerTransform") when the matrix is not close to rigid.
Rigid3 MakeRigid(const Eigen::Matrix4d& matrix, std::string_view source,
                 const RigidTolerance& tolerance = {}, RigidCheck* check = nullptr);

// Rotation angle in [0, π] radians of a rotation matrix. Uses atan2 of the skew-symmetric part
// and the trace rather than acos((trace − 1) / 2), which loses half the digits near 0 and π.
double RotationAngle(const Eigen::Matrix3d& rotation);
inline double RotationAngle(const Rigid3& transform) { return RotationAngle(transform.linear()); }

// Pose between `from` (fraction 0) and `to` (fraction 1): SLERP on the rotation along the
// shorter arc, linear on the translation. Fractions outside [0, 1] extrapolate.
Rigid3 Interpolate(const Rigid3& from, const Rigid3& to, double fraction);

// Rigid transform from a unit quaternion (any sign) and a translation.
Rigid3 MakeRigid(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation);

constexpr double kPi = 3.14159265358979323846;
constexpr double DegFromRad(double rad) { return rad * (180.0 / kPi); }
constexpr double RadFromDeg(double deg) { return deg * (kPi / 180.0); }

}  // namespace emtrust
