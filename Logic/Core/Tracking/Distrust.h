#pragma once

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// Distrust of one shaft-sensor sample (Feuerstein et al. 2008, eq. 1–2): the loop
// Shaft → ShaftBody → Tracker → EmBody → EmTracker → Shaft, which is the identity in an
// error-free setup, and its size δ = ‖t_δ‖ + w · angle(R_δ) in degrees.
struct Distrust {
  double translation_mm = 0.0;
  double rotation_deg = 0.0;
  double value = 0.0;  // translation_mm + rotationWeight_mmPerDeg * rotation_deg
};

// The paper weights 1 mm against 3° by the trackers' stated RMS errors.
constexpr double kDefaultRotationWeight_mmPerDeg = 3.0;

// T_δ = ShaftToEmTracker⁻¹ · EmTrackerToEmBody⁻¹ · EmBodyToTracker⁻¹ · ShaftBodyToTracker ·
//       ShaftToShaftBody  (eq. 1, in PLUS names; maps Shaft to Shaft).
Rigid3 DistrustLoop(const Rigid3& shaftToShaftBody, const Rigid3& emTrackerToEmBody,
                    const Rigid3& shaftBodyToTracker, const Rigid3& emBodyToTracker,
                    const Rigid3& shaftToEmTracker);

// δ of eq. 2 for a loop transform.
Distrust DistrustOfLoop(const Rigid3& loop,
                        double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg);

}  // namespace emtrust
