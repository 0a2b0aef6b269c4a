#include "IGTL/Devices/Streamer.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <thread>

namespace emtrust {

Streamer::Streamer(DeviceSource& source, const ServePlan& plan, MessageSink sink,
                   StreamClock& clock)
    : source_(source), ownPlan_(std::make_unique<ServePlanSlot>(plan)), clock_(clock) {
  outputs_.push_back({ownPlan_.get(), std::move(sink)});
}

Streamer::Streamer(DeviceSource& source, const ServePlanSlot& plan, MessageSink sink,
                   StreamClock& clock)
    : source_(source), outputs_{{&plan, std::move(sink)}}, clock_(clock) {}

Streamer::Streamer(DeviceSource& source, std::vector<StreamOutput> outputs, StreamClock& clock)
    : source_(source), outputs_(std::move(outputs)), clock_(clock) {}

StreamStats Streamer::Run(const std::atomic<bool>& stop) {
  std::vector<std::unique_ptr<DeviceSource>> lanes = source_.TakeLanes();
  if (!lanes.empty()) return RunLanes(std::move(lanes), stop);
  std::optional<DeviceSample> first;
  if (!stop) first = source_.Next();
  if (!first) return StreamStats{0, 0, {}, !stop};
  return RunLane(source_, std::move(first), TimeBase{clock_.Now_s(), first->timestamp_s}, stop);
}

StreamStats Streamer::RunLane(DeviceSource& lane, std::optional<DeviceSample> sample,
                              const TimeBase& base, const std::atomic<bool>& stop) {
  StreamStats stats;
  while (sample) {
    const double due_s = base.start_s + (sample->timestamp_s - base.first_s) / speed_;
    if (!clock_.SleepUntil(due_s, stop)) return stats;
    if (due_) {
      std::lock_guard<std::mutex> lock(sampleSinkMutex_);
      due_(*sample, due_s);
    }
    // Not under the lock: a sink that encodes a frame's pixels takes long, and another lane's
    // samples must not wait for it.
    for (const StreamOutput& output : outputs_) {
      const std::vector<Message> messages = output.plan->Current()->Messages(*sample, due_s);
      for (const Message& message : messages) {
        output.sink(message);
        ++stats.messagesOf[DeviceName(message)];
      }
      stats.messages += messages.size();
    }
    if (sent_) {
      std::lock_guard<std::mutex> lock(sampleSinkMutex_);
      sent_(*sample, due_s);
    }
    ++stats.samples;
    if (stop) return stats;
    sample = lane.Next();
  }
  stats.sourceEnded = true;
  return stats;
}

StreamStats Streamer::RunLanes(std::vector<std::unique_ptr<DeviceSource>> lanes,
                               const std::atomic<bool>& stop) {
  // Every lane's first sample before any is sent: the earliest sets the time base of all.
  std::vector<std::optional<DeviceSample>> firsts;
  for (auto& lane : lanes) firsts.push_back(stop ? std::nullopt : lane->Next());
  TimeBase base{clock_.Now_s(), 0.0};
  bool any = false;
  for (const auto& first : firsts) {
    if (!first) continue;
    base.first_s = any ? std::min(base.first_s, first->timestamp_s) : first->timestamp_s;
    any = true;
  }
  if (!any) return StreamStats{0, 0, {}, !stop};

  std::atomic<bool> halt{false};  // `stop`, or a lane that failed
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = lanes.size();
  std::vector<StreamStats> stats(lanes.size());
  std::exception_ptr error;
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    threads.emplace_back([&, i] {
      try {
        stats[i] = RunLane(*lanes[i], std::move(firsts[i]), base, halt);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        halt = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      finished.notify_all();
    });
  }
  {
    // `stop` is the caller's: it is looked at here, as often as the clock's sleeps look at it.
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0) {
      if (stop) halt = true;
      finished.wait_for(lock, std::chrono::milliseconds(10));
    }
  }
  for (std::thread& thread : threads) thread.join();
  if (error) std::rethrow_exception(error);
  StreamStats all;
  all.sourceEnded = !stop;
  for (const StreamStats& lane : stats) {
    all.samples += lane.samples;
    all.messages += lane.messages;
    for (const auto& [name, count] : lane.messagesOf) all.messagesOf[name] += count;
    all.sourceEnded = all.sourceEnded && lane.sourceEnded;
  }
  return all;
}

}  // namespace emtrust
