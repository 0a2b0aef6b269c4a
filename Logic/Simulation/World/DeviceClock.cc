#include "Simulation/World/DeviceClock.h"

#include <algorithm>
#include <cmath>

namespace emtrust::world {

SampleTime NthSampleTime(const StreamClock& clock, long index, Random& jitter) {
  const double period_s = 1.0 / clock.rate_Hz;
  // A fresh distribution per draw: std::normal_distribution caches its second value, and the
  // live source must give the same times as the batch whatever it draws in between.
  std::normal_distribution<double> normal(0.0, 1.0);
  SampleTime time;
  time.true_s = double(index) * period_s;
  const double late_s =
      std::clamp(clock.jitter_s * normal(jitter), -period_s / 3.0, period_s / 3.0);
  time.recorded_s = time.true_s + clock.latency_s + late_s;
  return time;
}

std::vector<SampleTime> SampleTimes(const StreamClock& clock, double duration_s, Random& jitter) {
  const long count = long(std::floor(duration_s * clock.rate_Hz)) + 1;
  std::vector<SampleTime> times;
  times.reserve(std::size_t(count));
  for (long i = 0; i < count; ++i) times.push_back(NthSampleTime(clock, i, jitter));
  return times;
}

}  // namespace emtrust::world
