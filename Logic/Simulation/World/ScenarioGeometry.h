#pragma once

#include "Simulation/World/SceneState.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// Poses the scenarios share, all drawn from the motion generator.

// The transducer's reference orientation: the shaft (Shaft z) pointing along the transmitter's
// −x axis, towards it, as a transducer held over the table does.
Eigen::Matrix3d ReferenceShaftRotation();

// A shaft-sensor pose with the whole bent tip inside the working volume (the shaft sensor at
// least 70 mm from its near x face), turned up to `maxRotation_rad` about a random axis.
Rigid3 RandomShaftPose(Random& random, const WorldConfig& config, double maxRotation_rad);

// The tip sensor's and the shaft sensor's midpoint, and the shaft axis, in EmTracker coordinates.
Eigen::Vector3d SensorMidpoint(const WorldConfig& config, const SceneState& scene);

// A rod whose axis passes `distance_mm` from `point_mm` (EmTracker) on the side `towards`
// (a unit vector; only its part perpendicular to `shaftAxis` counts), its axis turned by
// `angle_rad` from `shaftAxis` about that side.
Rod RodNear(const WorldConfig& config, const Eigen::Vector3d& point_mm,
            const Eigen::Vector3d& shaftAxis, const Eigen::Vector3d& towards, double distance_mm,
            double angle_rad);

// LapBodyToTracker with the camera `distance_mm` from the tip sensor looking at it from
// `direction` (EmTracker coordinates; the side away from the table is +z).
Rigid3 LaparoscopeAt(const WorldConfig& config, const SceneState& scene,
                     const Eigen::Vector3d& direction, double distance_mm);

}  // namespace emtrust::world
