#include "Host/StreamTable.h"

namespace emtrust {

namespace {
constexpr double kWindow_s = 1.0;
}

void StreamTable::Count(const Message& message, double now_s) {
  const std::string& name = DeviceName(message);
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = streams_.find(name);
  if (found == streams_.end()) {
    found = streams_.emplace(name, Stream{}).first;
    found->second.type = DeviceType(message);
    found->second.windowStart_s = now_s;
  }
  Stream& stream = found->second;
  ++stream.messages;
  stream.last_s = now_s;
  ++stream.windowMessages;
  const double window_s = now_s - stream.windowStart_s;
  if (window_s >= kWindow_s) {
    stream.rate_Hz = static_cast<double>(stream.windowMessages) / window_s;
    stream.windowStart_s = now_s;
    stream.windowMessages = 0;
  }
}

std::vector<StreamStatus> StreamTable::Read(double now_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StreamStatus> out;
  out.reserve(streams_.size());
  for (const auto& [name, stream] : streams_) {
    StreamStatus status;
    status.name = name;
    status.type = stream.type;
    status.messages = stream.messages;
    status.age_s = now_s - stream.last_s;
    // A stream that fell silent has no rate, whatever its last window measured.
    status.rate_Hz = status.age_s > 2 * kWindow_s ? 0.0 : stream.rate_Hz;
    out.push_back(std::move(status));
  }
  return out;
}

void StreamTable::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  streams_.clear();
}

}  // namespace emtrust
