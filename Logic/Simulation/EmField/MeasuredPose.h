#pragma once

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/EmField/EmFieldScene.h"
#include "Simulation/EmField/PoseSolver.h"

namespace emtrust {

// The pose an EM tracker reports for a sensor truly at `sensorToEmTracker` in `scene`: the field
// matrix with all the metal, solved with the free-space model as the real tracker does. Started
// from the true pose, so the tracker is taken to follow the continuous solution (a tracker that
// tracks from its previous pose does). Deterministic and noise-free; allocates nothing.
Rigid3 MeasuredPose(const Rigid3& sensorToEmTracker, const EmFieldScene& scene,
                    PoseFit* fit = nullptr);

}  // namespace emtrust
