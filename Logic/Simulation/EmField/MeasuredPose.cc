#include "Simulation/EmField/MeasuredPose.h"

#include "Simulation/EmField/FieldMatrix.h"

namespace emtrust {

Rigid3 MeasuredPose(const Rigid3& sensorToEmTracker, const EmFieldScene& scene, PoseFit* fit) {
  return SolvePose(FieldMatrix(sensorToEmTracker, scene), sensorToEmTracker, fit);
}

}  // namespace emtrust
