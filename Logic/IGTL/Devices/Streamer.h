#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "IGTL/Devices/DeviceSource.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/ServePlanSlot.h"
#include "IGTL/Devices/StreamClock.h"

namespace emtrust {

// Where the streamer's messages go: IgtlServer::Broadcast in the server, a vector in tests.
using MessageSink = std::function<void(const Message&)>;
// Sees each sample once its messages are out, with the UTC time they were stamped with.
using SentSampleSink = std::function<void(const DeviceSample&, double sent_s)>;

// One server a source is streamed to: what its plan makes of each sample goes to its sink. A
// device set with more than one PlusOpenIGTLinkServer (the laparoscope's video on a port of its
// own) has one output per server.
struct StreamOutput {
  const ServePlanSlot* plan = nullptr;
  MessageSink sink;
};

struct StreamStats {
  std::uint64_t samples = 0;
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> messagesOf;  // by device name, over every output
  bool sourceEnded = false;                         // false: stopped on request
};

// Sends a source's samples at their recorded pace, like PLUS's SavedDataSource: sample k goes
// out (start + t_k − t_0) after the first, stamped with that same UTC time, so a receiver sees
// the recording's intervals on today's clock. A late sample is sent at once, never skipped.
//
// A source made of devices that deliver on their own (DeviceSource::TakeLanes: the simulator) is
// streamed lane by lane, each on a thread of its own and all on one time base, as PlusServer's
// devices acquire: what one device takes to make a sample (a 1080p frame rendered) delays no
// other device's. The wire shows what PlusServer's does, each device's messages when they are
// due, in one stream: the sink is then called from several threads at once, and must be
// thread-safe; a lane's messages reach it in the lane's order.
class Streamer {
 public:
  Streamer(DeviceSource& source, const ServePlan& plan, MessageSink sink, StreamClock& clock);
  // Serves each sample by the plan in `plan` when the sample is due (see ServePlanSlot).
  Streamer(DeviceSource& source, const ServePlanSlot& plan, MessageSink sink, StreamClock& clock);
  // Serves each sample to every output, by its plan, in the order given.
  Streamer(DeviceSource& source, std::vector<StreamOutput> outputs, StreamClock& clock);

  // Streams until the source ends (every lane has) or `stop` is set, on the calling thread and
  // the lanes' threads; rethrows what a lane's source threw, once the other lanes have stopped.
  StreamStats Run(const std::atomic<bool>& stop);
  // Optional: e.g. the recorder of the simulator's ground truth. Calls are never concurrent.
  void SetSentSampleSink(SentSampleSink sink) { sent_ = std::move(sink); }
  // Optional: sees each sample just before its messages go to the sink, with the time they are
  // stamped with (the in-process simulator keeps the truth where the pipeline will look).
  // Calls are never concurrent.
  void SetDueSampleSink(SentSampleSink sink) { due_ = std::move(sink); }
  // The source's time runs `factor` times faster than the clock: a sample (t_k − t_0) after the
  // first goes out, and is stamped, (t_k − t_0) / factor after it. 1 unless set; for a soak test
  // of hours in less.
  void SetSpeed(double factor) { speed_ = factor; }

 private:
  struct TimeBase {
    double start_s = 0.0;  // the clock when the first sample went out
    double first_s = 0.0;  // the source's time of the first sample
  };
  // Sends `first` and what follows it from `lane` until it ends or `stop`.
  StreamStats RunLane(DeviceSource& lane, std::optional<DeviceSample> first, const TimeBase& base,
                      const std::atomic<bool>& stop);
  StreamStats RunLanes(std::vector<std::unique_ptr<DeviceSource>> lanes,
                       const std::atomic<bool>& stop);

  DeviceSource& source_;
  std::unique_ptr<ServePlanSlot> ownPlan_;  // the fixed plan, when given one
  std::vector<StreamOutput> outputs_;
  StreamClock& clock_;
  SentSampleSink sent_;
  SentSampleSink due_;
  double speed_ = 1.0;
  std::mutex sampleSinkMutex_;  // due_ and sent_ see one sample at a time
};

}  // namespace emtrust
