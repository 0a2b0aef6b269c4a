#pragma once

#include <vector>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust::testing {

// A smooth stand-in for EM field distortion, for tests of the detection and correction logic
// (the simulator's physical model replaces it where physics matters). Each source is a piece of
// metal at a point of the transmitter's frame; the pose error it causes decays with the cube of
// the distance, like the field of the eddy-current dipole a conductor forms, so that two sensors
// close together see similar errors and far ones see almost none.
struct DistortionSource {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();  // EmTracker coordinates
  double translationAt50mm_mm = 5.0;                      // size of the position error 50 mm away
  double rotationAt50mm_deg = 2.0;  // size of the orientation error 50 mm away
  Eigen::Vector3d rotationAxis = Eigen::Vector3d::UnitZ();
  double coreRadius_mm = 15.0;  // keeps the error finite at the source
};

class SyntheticDistortion {
 public:
  SyntheticDistortion() = default;
  explicit SyntheticDistortion(std::vector<DistortionSource> sources)
      : sources_(std::move(sources)) {}

  // The pose a sensor at `truth` (SensorToEmTracker) reports: its position pushed along the
  // direction from each source (tilted 30° so it is not purely radial) and its orientation turned
  // about the source's axis, both by the decayed strength.
  Rigid3 Distort(const Rigid3& truth) const;

  bool empty() const { return sources_.empty(); }

 private:
  std::vector<DistortionSource> sources_;
};

}  // namespace emtrust::testing
