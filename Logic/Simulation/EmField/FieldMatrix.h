#pragma once

#include <Eigen/Core>

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/EmField/EmFieldScene.h"

namespace emtrust {

// The transmitter is three orthogonal unit dipole coils at the EmTracker origin, along its axes,
// driven one after the other (quasi-static). What the sensor measures per cycle is the field of
// each coil at its position, in its own axes: the 3x3 field matrix.

// Fields of the three coils at `position_mm`, in EmTracker axes (column k: coil k), with all the
// scene's metal: transmitter + plate images + rods' induced dipoles.
Eigen::Matrix3d CoilFields(const Eigen::Vector3d& position_mm, const EmFieldScene& scene);

// The field matrix a sensor at `sensorToEmTracker` measures: Rᵀ CoilFields(t), with R and t the
// rotation and translation of `sensorToEmTracker` (Rᵀ takes EmTracker axes to sensor axes).
Eigen::Matrix3d FieldMatrix(const Rigid3& sensorToEmTracker, const EmFieldScene& scene);

}  // namespace emtrust
