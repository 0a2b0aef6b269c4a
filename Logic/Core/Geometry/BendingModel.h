#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// The two bending parameters of the flexible tip (radians): `a` bends the section towards its
// base frame's +x, `b` towards +y; together they bend it by θ = hypot(a, b) in the plane at
// atan2(b, a). They are what the transducer's two steering wheels set.
struct Bending {
  double a_rad = 0.0;
  double b_rad = 0.0;
};

// The tip sensor's pose relative to the shaft sensor as a function of the bending (Feuerstein et
// al., IEEE TMI 2009: the flexible tip bends in two degrees of freedom about the rigid shaft):
//   TipToShaft(a, b) = BendBaseToShaft · BendEndToBendBase(a, b; L) · TipToBendEnd.
// The bending section is a constant-curvature arc of length L tangent to the base's z axis;
// L = 0 is a hinge (a joint of two axes at the base's origin). The sensors sit at any poses
// before (BendBaseToShaft) and after (TipToBendEnd) the section.
//
// The base's roll about its own z axis cannot be told from a turn of the (a, b) plane and of
// TipToBendEnd about the end's z: the model is kept in the canonical form where the base's
// rotation is the shortest arc from Shaft z to the section's axis (a rotation about an axis in
// Shaft's xy plane), which fixes the plane's zero.
struct BendingModel {
  Rigid3 bendBaseToShaft = Rigid3::Identity();  // canonical: no roll about its own z
  Rigid3 tipToBendEnd = Rigid3::Identity();
  double length_mm = 0.0;  // L ≥ 0
};

// (1 − cos θ)/θ² and sin θ / θ as functions of θ² (smooth through 0, by series below 1e-8).
template <typename T>
void ArcFactors(const T& theta2, T* versineOverTheta2, T* sineOverTheta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (theta2 < T(1e-8)) {
    *versineOverTheta2 = T(0.5) - theta2 / T(24.0);
    *sineOverTheta = T(1.0) - theta2 / T(6.0);
    return;
  }
  const T theta = sqrt(theta2);
  *versineOverTheta2 = (T(1.0) - cos(theta)) / theta2;
  *sineOverTheta = sin(theta) / theta;
}

// BendEndToBendBase of the arc: its rotation as a rotation vector (−b, a, 0) (θ about the normal
// of the bending plane) and its translation L · ((1 − cos θ)/θ² · (a, b, 0) + sin θ/θ · z).
template <typename T>
void ArcEnd(const T& a, const T& b, const T& length, T rotationVector[3], T translation[3]) {
  T versine, sine;
  ArcFactors(a * a + b * b, &versine, &sine);
  rotationVector[0] = -b;
  rotationVector[1] = a;
  rotationVector[2] = T(0.0);
  translation[0] = length * versine * a;
  translation[1] = length * versine * b;
  translation[2] = length * sine;
}

Rigid3 BendEndToBendBase(const Bending& bending, double length_mm);
Rigid3 TipToShaftOf(const BendingModel& model, const Bending& bending);

// The same model in canonical form (the base's roll moved into the plane's zero and
// TipToBendEnd), and the turn ψ of the (a, b) plane that maps `model`'s bendings to the
// canonical model's: (a', b') = Rz(ψ)·(a, b).
BendingModel Canonical(const BendingModel& model, double* planeTurn_rad = nullptr);
Bending Turned(const Bending& bending, double planeTurn_rad);

// A hinge (L = 0) has no straight pose of its own: any swing Q taken from the bendings into
// both sensors' mounts (base · Q, Q · end, bendings Q⁻¹ · exp(w) · Q⁻¹, which is again a swing)
// gives the same poses. Its straight pose is taken as the mean rotation of `bendings`, which
// this sets, then the canonical form; for L > 0 the arc fixes it and nothing changes.
void CentreHinge(BendingModel* model, std::vector<Bending>* bendings);
// The same move for any L: exact for a hinge, for a section the start of a fit whose straight
// pose is held at the sweep's mean (BendingCalibration).
void Recentre(BendingModel* model, std::vector<Bending>* bendings);

}  // namespace emtrust
