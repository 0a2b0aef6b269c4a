#pragma once

#include <vector>

#include "Core/Calibration/HandEyeStation.h"
#include "Support/RandomPoses.h"

namespace emtrust::testing {

// The paper's EM working volume (transmitter coordinates, mm): x 200–360, y and z ±150.
struct WorkingVolume {
  Eigen::Vector3d min_mm{200.0, -150.0, -150.0};
  Eigen::Vector3d max_mm{360.0, 150.0, 150.0};
};

// A seeded synthetic magneto-optic setup with known true calibrations: where the transmitter
// stands in the optical tracker, how the shaft sensor sits under its optical body, and where the
// tip sensor sits relative to the shaft sensor when the tip is straight.
struct SyntheticSetup {
  Rigid3 shaftToShaftBody;   // true X
  Rigid3 emTrackerToEmBody;  // true Y
  Rigid3 emBodyToTracker;    // transmitter body, fixed during a recording
  Rigid3 tipToShaft;         // straight tip
  TrackerNoise opticalNoise = kPaperOpticalNoise;
  TrackerNoise emNoise = kPaperEmNoise;
  WorkingVolume volume;

  // Plausible geometry: X and Y with offsets of tens of mm and arbitrary rotations, the
  // transmitter about a metre from the optical tracker.
  static SyntheticSetup Make(Random& random);

  // True ShaftToEmTracker for a shaft-sensor position and a rotation of up to `maxRotation_rad`
  // from the setup's reference orientation (sensor pointing along the transmitter's −x axis,
  // towards it, as a transducer held over the table does). `maxRotation_rad` ≥ π gives any
  // orientation.
  Rigid3 RandomShaftToEmTracker(Random& random, double maxRotation_rad) const;

  // The three noise-free measurements for a true ShaftToEmTracker.
  HandEyeStation TrueStation(const Rigid3& shaftToEmTracker) const;

  // The same with the trackers' noise (optical on both bodies, EM on the sensor).
  HandEyeStation NoisyStation(Random& random, const Rigid3& shaftToEmTracker) const;

  // `count` stations spread over the working volume with rotations up to `maxRotation_rad`,
  // noisy unless `noiseFree`.
  std::vector<HandEyeStation> Stations(Random& random, int count, double maxRotation_rad,
                                       bool noiseFree) const;
};

// `pose` measured by a tracker with the given noise: the orientation perturbed about the
// body's own origin, the position moved by an isotropic Gaussian error.
Rigid3 Perturb(Random& random, const Rigid3& pose, const TrackerNoise& noise);

}  // namespace emtrust::testing
