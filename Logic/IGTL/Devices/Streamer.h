#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "IGTL/Devices/DeviceSource.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/ServePlanSlot.h"
#include "IGTL/Devices/StreamClock.h"

namespace emtrust {

// Where the streamer's messages go: IgtlServer::Broadcast in the server, a vector in tests.
using MessageSink = std::function<void(const Message&)>;
// Sees each sample once its messages are out, with the UTC time they were stamped with.
using SentSampleSink = std::function<void(const DeviceSample&, double sent_s)>;

struct StreamStats {
  std::uint64_t samples = 0;
  std::uint64_t messages = 0;
  bool sourceEnded = false;  // false: stopped on request
};

// Sends a source's samples at their recorded pace, like PLUS's SavedDataSource: sample k goes
// out (start + t_k − t_0) after the first, stamped with that same UTC time, so a receiver sees
// the recording's intervals on today's clock. A late sample is sent at once, never skipped.
class Streamer {
 public:
  Streamer(DeviceSource& source, const ServePlan& plan, MessageSink sink, StreamClock& clock);
  // Serves each sample by the plan in `plan` when the sample is due (see ServePlanSlot).
  Streamer(DeviceSource& source, const ServePlanSlot& plan, MessageSink sink, StreamClock& clock);

  // Streams until the source ends or `stop` is set, on the calling thread.
  StreamStats Run(const std::atomic<bool>& stop);
  // Optional: e.g. the recorder of the simulator's ground truth.
  void SetSentSampleSink(SentSampleSink sink) { sent_ = std::move(sink); }

 private:
  DeviceSource& source_;
  std::unique_ptr<ServePlanSlot> ownPlan_;  // the fixed plan, when given one
  const ServePlanSlot& plan_;
  MessageSink sink_;
  StreamClock& clock_;
  SentSampleSink sent_;
};

}  // namespace emtrust
