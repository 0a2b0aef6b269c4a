#pragma once

#include <random>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust::testing {

// Seeded random geometry for tests, benchmarks and synthetic recordings. Every function draws
// from the generator it is given, so a seed fixes the whole sequence.
using Random = std::mt19937_64;

// Rotation uniformly distributed over SO(3) (a normalised 4D Gaussian quaternion).
Eigen::Matrix3d RandomRotation(Random& random);

// Rotation about a uniformly random axis by an angle drawn uniformly from [0, maxAngle_rad].
Eigen::Matrix3d RandomRotationUpTo(Random& random, double maxAngle_rad);

// Uniformly random unit vector.
Eigen::Vector3d RandomUnitVector(Random& random);

// Pose with a rotation uniform over SO(3) and each translation component uniform in
// [−halfRange_mm, halfRange_mm].
Rigid3 RandomPose(Random& random, double halfRange_mm);

// Small perturbation: isotropic Gaussian translation with the given RMS (of the 3D vector) and a
// rotation about a random axis whose angle has the given RMS. Models tracker noise as
// manufacturers state it (RMS of the 3D position error and of the orientation error).
Rigid3 RandomNoise(Random& random, double translationRms_mm, double rotationRms_rad);

}  // namespace emtrust::testing
