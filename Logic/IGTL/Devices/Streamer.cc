#include "IGTL/Devices/Streamer.h"

namespace emtrust {

Streamer::Streamer(DeviceSource& source, const ServePlan& plan, MessageSink sink,
                   StreamClock& clock)
    : source_(source),
      ownPlan_(std::make_unique<ServePlanSlot>(plan)),
      plan_(*ownPlan_),
      sink_(std::move(sink)),
      clock_(clock) {}

Streamer::Streamer(DeviceSource& source, const ServePlanSlot& plan, MessageSink sink,
                   StreamClock& clock)
    : source_(source), plan_(plan), sink_(std::move(sink)), clock_(clock) {}

StreamStats Streamer::Run(const std::atomic<bool>& stop) {
  StreamStats stats;
  double start_s = 0.0;
  double firstSample_s = 0.0;
  while (!stop) {
    std::optional<DeviceSample> sample = source_.Next();
    if (!sample) {
      stats.sourceEnded = true;
      break;
    }
    if (stats.samples == 0) {
      start_s = clock_.Now_s();
      firstSample_s = sample->timestamp_s;
    }
    const double due_s = start_s + (sample->timestamp_s - firstSample_s);
    if (!clock_.SleepUntil(due_s, stop)) break;
    for (const Message& message : plan_.Current()->Messages(*sample, due_s)) {
      sink_(message);
      ++stats.messages;
    }
    if (sent_) sent_(*sample, due_s);
    ++stats.samples;
  }
  return stats;
}

}  // namespace emtrust
