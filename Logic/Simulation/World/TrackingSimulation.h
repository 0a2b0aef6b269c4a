#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "Simulation/World/DeviceClock.h"
#include "Simulation/World/World.h"

namespace emtrust::world {

// A tracked pose as a device delivers it.
struct TrackedPose {
  Rigid3 pose = Rigid3::Identity();
  bool valid = true;
};

// One sample of the optical tracker: every body at once, hidden ones invalid.
struct OpticalSample {
  double trueTime_s = 0.0;
  double time_s = 0.0;  // recorded
  std::array<TrackedPose, kOpticalBodyCount> bodies;
};

// One sample of the EM tracker (Shaft, Tip and, on the calibration cylinder, its sensor) with
// the truth at its acquisition time.
struct EmSample {
  double trueTime_s = 0.0;
  double time_s = 0.0;  // recorded
  bool recording = true;
  TrackedPose shaft;
  TrackedPose tip;
  std::optional<TrackedPose> cylinder;
  Rigid3 shaftTrueToTracker = Rigid3::Identity();
  Rigid3 tipTrueToTracker = Rigid3::Identity();
  double tipError_mm = 0.0;  // measured vs true tip position, when the tip sample is valid
  const char* distortion = "none";
};

struct TrackingRecord {
  std::vector<OpticalSample> optical;
  std::vector<EmSample> em;
};

// One sample of each tracker at `time`, as SimulateTracking takes them; a live source calls
// these per sample, with the same generators, to get the same record.
OpticalSample MeasureOptical(const World& world, const SampleTime& time, Random& noise);
EmSample MeasureEmSample(const World& world, const SampleTime& time, Random& noise);

// Runs both trackers through the world's whole scenario. Noise, jitter and motion come from
// separate generators seeded from `seed`, so the same seed gives the same record.
TrackingRecord SimulateTracking(const World& world, std::uint64_t seed);

}  // namespace emtrust::world
