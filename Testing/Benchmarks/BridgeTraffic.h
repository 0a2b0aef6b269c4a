#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "Pipeline/OnlineRig.h"

namespace emtrust::benchmarks {

// The traffic of one latency measurement, through `emtrust run` or straight from the upstream
// server to a client: a schedule of tracking samples, B-scans and video frames, each stamped
// uniquely, sent by an in-process IgtlServer as PlusServer would, and a downstream client whose
// thread notes when the result of each one arrives.

using Clock = std::chrono::steady_clock;

// Upstream stamps are kEpoch_s + the event's time: far from the bridge's own epoch clock, so that
// the UNKNOWN statuses it stamps with its host clock never match an event.
inline constexpr double kEpoch_s = 1000.0;
inline constexpr double kTrackingPeriod_s = 0.004;  // 250 Hz

enum class EventKind { kTracking, kBScan, kVideo };

struct Event {
  double time_s = 0.0;  // since the start of the schedule
  EventKind kind = EventKind::kTracking;
};

struct Schedule {
  std::vector<Event> events;  // in time order
  int videoWidth = 720;
  int videoHeight = 576;
  double warmup_s = 0.0;  // events before this are sent, not counted (first frames allocate)
};

struct VideoStream {
  int width = 720;
  int height = 576;
  double framesPerSecond = 25.0;
};

// Tracking at 250 Hz for `duration_s`; with `video`, 820×616 B-scans at 30 Hz and its frames
// between the tracking samples.
Schedule RealTimeSchedule(double duration_s, std::optional<VideoStream> video = std::nullopt);
// `samples` tracking samples on the 250 Hz grid with `frames` B-scans and video frames spread
// evenly among them, for sending as fast as the receiver keeps up.
Schedule LongSchedule(int samples, int frames);

// Which downstream message carries the result of a tracking sample, and of a video frame.
struct ResultNames {
  std::string tracking;  // STRING EMTrustStatus (bridge) or TRANSFORM TipToEmTracker (direct)
  std::string video;     // IMAGE Overlay (bridge) or Video_Video (direct)
};

// The upstream servers of a device set: everything on one, or the laparoscope's video on a
// second (`video`), as the project's device sets serve it.
struct Upstreams {
  IgtlServer* tracking = nullptr;  // the tracking and the B-scans
  IgtlServer* video = nullptr;     // the video frames; the tracking's server when null
};

// Encodes and broadcasts the schedule's events, poses from the rig the calibration was made of.
class UpstreamSender {
 public:
  UpstreamSender(const testing::OnlineRig& rig, const Schedule& schedule);
  // Sends event `index`; returns the time just before the broadcast of the message that
  // completes it (for tracking: TipToEmTracker, the last of the sample's five).
  Clock::time_point Send(std::size_t index, const Upstreams& servers);
  Clock::time_point Send(std::size_t index, IgtlServer& server) { return Send(index, {&server}); }

 private:
  static std::shared_ptr<const Bytes> Restamped(const Bytes& encoded, double stamp_s);

  const testing::OnlineRig& rig_;
  const Schedule& schedule_;
  // Images encoded once, their header stamp replaced per send (the CRC covers the body only):
  // encoding frames would take this process's time from the bridge on the same two cores, which
  // PlusServer, on its own machine, does not.
  Bytes bscan_;
  Bytes frame_;
};

// A downstream client, one connection per port (the results, and the video where it has a port
// of its own), whose threads note, per event, when its result was popped.
class ResultCollector {
 public:
  ResultCollector(std::uint16_t port, ResultNames names, const Schedule& schedule)
      : ResultCollector(std::vector<std::uint16_t>{port}, std::move(names), schedule) {}
  ResultCollector(const std::vector<std::uint16_t>& ports, ResultNames names,
                  const Schedule& schedule);
  ~ResultCollector() { Stop(); }
  ResultCollector(const ResultCollector&) = delete;
  ResultCollector& operator=(const ResultCollector&) = delete;

  bool WaitConnected() const;
  std::size_t matched() const { return matched_; }
  // Video frames whose Overlay will never come: a later frame's came first. The bridge draws only
  // the newest of the frames queued while it drew the last one, and keeps their order.
  std::size_t superseded() const { return superseded_; }
  // Events answered: by their result, or, for a frame, by a newer frame's.
  std::size_t answered() const { return matched_ + superseded_; }
  // Waits, bounded by `timeout`, until `count` events have been answered; whether they were.
  bool WaitAnswered(std::size_t count, Clock::duration timeout) const;
  // Joins the thread; arrivals() is complete after it.
  void Stop();
  // Per event; Clock::time_point{} for a result that never arrived.
  const std::vector<Clock::time_point>& arrivals() const { return arrivals_; }
  // Of the first connection (the results').
  IgtlClientStats stats() const { return clients_.front()->stats(); }

 private:
  void Run(IgtlClient& client);
  void Note(const Message& message, Clock::time_point at);
  void PassOverFramesBefore(std::size_t event);

  ResultNames names_;
  std::unordered_map<long long, std::size_t> eventOfStamp_us_;
  std::vector<Clock::time_point> arrivals_;
  std::vector<std::size_t> frameEvents_;  // the counted video events, in order
  std::size_t nextFrame_ = 0;             // in frameEvents_: the first not yet passed over
  std::vector<std::unique_ptr<IgtlClient>> clients_;
  std::atomic<std::size_t> matched_{0};
  std::atomic<std::size_t> superseded_{0};
  std::atomic<bool> stopping_{false};
  std::vector<std::thread> threads_;
};

// Sends every event at its time after now; the send times.
std::vector<Clock::time_point> SendPaced(const Schedule& schedule, UpstreamSender& sender,
                                         const Upstreams& servers);

struct Percentiles {
  double p50_us = 0.0;
  double p99_us = 0.0;
  std::size_t dropped = 0;  // counted events whose result never arrived
};

// Arrival − send of the counted events of `kind`.
Percentiles LatencyOf(const Schedule& schedule, EventKind kind,
                      const std::vector<Clock::time_point>& sent,
                      const std::vector<Clock::time_point>& arrivals);

// Events of `kind` after the warm-up.
std::size_t CountedEvents(const Schedule& schedule, EventKind kind);

}  // namespace emtrust::benchmarks
