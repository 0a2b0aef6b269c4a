#pragma once

#include <vector>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// One hand-eye station: the transducer held still and seen by both trackers at once.
// X = ShaftToShaftBody and Y = EmTrackerToEmBody close the loop
//   ShaftBodyToTracker · X == EmBodyToTracker · Y · ShaftToEmTracker.
struct HandEyeStation {
  Rigid3 shaftBodyToTracker = Rigid3::Identity();  // optical
  Rigid3 emBodyToTracker = Rigid3::Identity();     // optical
  Rigid3 shaftToEmTracker = Rigid3::Identity();    // electromagnetic
};

// P = EmBodyToTracker⁻¹ · ShaftBodyToTracker, the optical side of P · X == Y · ShaftToEmTracker.
inline Rigid3 ShaftBodyToEmBody(const HandEyeStation& station) {
  return station.emBodyToTracker.inverse() * station.shaftBodyToTracker;
}

// The stations with every pose checked and orthonormalised (CheckRigid, Orthonormalized).
// Throws InputError naming the station (1-based) and the pose when one is not close to rigid,
// NaN and Inf included: a corrupt pose is an error to fix, never a station to skip silently.
std::vector<HandEyeStation> CheckedStations(const std::vector<HandEyeStation>& stations,
                                            const RigidTolerance& tolerance = {});

// Stated RMS noise of one tracker's pose (3D position error and orientation angle).
struct TrackerNoise {
  double position_mm = 0.0;
  double rotation_deg = 0.0;
};

// The paper's manufacturer figures: optical (ARTtrack2, per body) and EM (Ascension 3D Guidance,
// static, mid-range transmitter).
constexpr TrackerNoise kPaperOpticalNoise{0.4, 0.12};
constexpr TrackerNoise kPaperEmNoise{1.4, 0.5};

}  // namespace emtrust
