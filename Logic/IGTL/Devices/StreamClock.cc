#include "IGTL/Devices/StreamClock.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace emtrust {

double SystemStreamClock::Now_s() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

bool SystemStreamClock::SleepUntil(double time_s, const std::atomic<bool>& stop) {
  constexpr double kSlice_s = 0.02;
  while (!stop) {
    const double left_s = time_s - Now_s();
    if (left_s <= 0.0) return true;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left_s, kSlice_s)));
  }
  return false;
}

}  // namespace emtrust
