#include "Simulation/World/DeviceClock.h"

#include <algorithm>
#include <cmath>

namespace emtrust::world {

std::vector<SampleTime> SampleTimes(const StreamClock& clock, double duration_s, Random& jitter) {
  const double period_s = 1.0 / clock.rate_Hz;
  const long count = long(std::floor(duration_s * clock.rate_Hz)) + 1;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<SampleTime> times;
  times.reserve(std::size_t(count));
  for (long i = 0; i < count; ++i) {
    SampleTime time;
    time.true_s = double(i) * period_s;
    const double late_s =
        std::clamp(clock.jitter_s * normal(jitter), -period_s / 3.0, period_s / 3.0);
    time.recorded_s = time.true_s + clock.latency_s + late_s;
    times.push_back(time);
  }
  return times;
}

}  // namespace emtrust::world
