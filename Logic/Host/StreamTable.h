#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "Host/OnlineSession.h"

namespace emtrust {

// Per upstream stream (device name): messages, rate over about the last second, age of the
// newest, by the host's clock. Counted on the tracking thread, read by the host's; after a
// stream's first message nothing is allocated.
class StreamTable {
 public:
  void Count(const Message& message, double now_s);
  std::vector<StreamStatus> Read(double now_s) const;
  void Clear();

 private:
  struct Stream {
    std::string type;
    std::uint64_t messages = 0;
    double last_s = 0.0;
    double windowStart_s = 0.0;
    std::uint64_t windowMessages = 0;
    double rate_Hz = 0.0;  // of the last complete window
  };
  mutable std::mutex mutex_;
  std::map<std::string, Stream, std::less<>> streams_;
};

}  // namespace emtrust
