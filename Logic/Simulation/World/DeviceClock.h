#pragma once

#include <vector>

#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// One sample of a device: when it was acquired (true time) and the timestamp it arrives with.
struct SampleTime {
  double true_s = 0.0;
  double recorded_s = 0.0;
};

// Sample `index` of a device running at `clock.rate_Hz` from true time 0, drawing its jitter
// from `jitter`: called for index 0, 1, 2, … in turn, it gives SampleTimes' sequence one by one,
// as a live device produces it.
SampleTime NthSampleTime(const StreamClock& clock, long index, Random& jitter);

// The samples of a device running at `clock.rate_Hz` from true time 0 to `duration_s`:
// recorded = true + latency + jitter. The jitter is Gaussian (RMS `clock.jitter_s`) clamped to
// a third of the period, so that timestamps keep their order.
std::vector<SampleTime> SampleTimes(const StreamClock& clock, double duration_s, Random& jitter);

}  // namespace emtrust::world
