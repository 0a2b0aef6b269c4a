#pragma once

#include <chrono>

namespace emtrust {

// Seconds on the epoch scale, as PLUS stamps its messages, but steady: staleness must not jump
// when the wall clock is set.
class HostClock {
 public:
  HostClock()
      : start_(std::chrono::steady_clock::now()),
        epoch_s_(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                     .count()) {}
  double Now() const {
    return epoch_s_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double epoch_s_;
};

}  // namespace emtrust
