#pragma once

#include <atomic>

namespace emtrust {

// The time a streamer paces by, injectable so that tests step it instead of sleeping.
class StreamClock {
 public:
  virtual ~StreamClock() = default;
  // UTC seconds since the Unix epoch, as OpenIGTLink headers carry them.
  virtual double Now_s() = 0;
  // Waits until Now_s() >= time_s; returns false early once `stop` is set.
  virtual bool SleepUntil(double time_s, const std::atomic<bool>& stop) = 0;
};

// The system's real-time clock; sleeps in slices short enough to notice `stop` within 20 ms.
class SystemStreamClock : public StreamClock {
 public:
  double Now_s() override;
  bool SleepUntil(double time_s, const std::atomic<bool>& stop) override;
};

}  // namespace emtrust
