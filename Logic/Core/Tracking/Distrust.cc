#include "Core/Tracking/Distrust.h"

namespace emtrust {

Rigid3 DistrustLoop(const Rigid3& shaftToShaftBody, const Rigid3& emTrackerToEmBody,
                    const Rigid3& shaftBodyToTracker, const Rigid3& emBodyToTracker,
                    const Rigid3& shaftToEmTracker) {
  return shaftToEmTracker.inverse() * emTrackerToEmBody.inverse() * emBodyToTracker.inverse() *
         shaftBodyToTracker * shaftToShaftBody;
}

Distrust DistrustOfLoop(const Rigid3& loop, double rotationWeight_mmPerDeg) {
  Distrust distrust;
  distrust.translation_mm = loop.translation().norm();
  distrust.rotation_deg = DegFromRad(RotationAngle(loop));
  distrust.value = distrust.translation_mm + rotationWeight_mmPerDeg * distrust.rotation_deg;
  return distrust;
}

}  // namespace emtrust
