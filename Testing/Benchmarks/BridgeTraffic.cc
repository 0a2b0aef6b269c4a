#include "BridgeTraffic.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "BridgeSetup.h"

namespace emtrust::benchmarks {

namespace {

constexpr double kBScanPeriod_s = 1.0 / 30.0;
// Frames between two tracking samples, so that every stamp names one event.
constexpr double kFrameShift_s = kTrackingPeriod_s / 2;

long long StampKey_us(double stamp_s) { return std::llround((stamp_s - kEpoch_s) * 1e6); }

bool Measured(EventKind kind) { return kind != EventKind::kBScan; }

bool Counted(const Schedule& schedule, std::size_t index) {
  const Event& event = schedule.events[index];
  return Measured(event.kind) && event.time_s >= schedule.warmup_s;
}

}  // namespace

Schedule RealTimeSchedule(double duration_s, std::optional<VideoStream> video) {
  Schedule schedule;
  schedule.warmup_s = 0.4;
  for (int i = 0; i * kTrackingPeriod_s < duration_s; ++i) {
    schedule.events.push_back({i * kTrackingPeriod_s, EventKind::kTracking});
  }
  if (video) {
    schedule.videoWidth = video->width;
    schedule.videoHeight = video->height;
    for (int i = 0; i * kBScanPeriod_s < duration_s; ++i) {
      schedule.events.push_back({i * kBScanPeriod_s, EventKind::kBScan});
    }
    const double period_s = 1.0 / video->framesPerSecond;
    for (int i = 0; i * period_s < duration_s; ++i) {
      schedule.events.push_back({i * period_s + kFrameShift_s, EventKind::kVideo});
    }
  }
  // A B-scan at the time of a tracking sample goes after it: the overlay then has its pose.
  std::stable_sort(schedule.events.begin(), schedule.events.end(),
                   [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  return schedule;
}

Schedule LongSchedule(int samples, int frames) {
  Schedule schedule;
  for (long long i = 0; i < samples; ++i) {
    const double time_s = i * kTrackingPeriod_s;
    schedule.events.push_back({time_s, EventKind::kTracking});
    if ((i + 1) * frames / samples == i * frames / samples) continue;  // `frames` in all
    schedule.events.push_back({time_s + kFrameShift_s, EventKind::kBScan});
    schedule.events.push_back({time_s + kFrameShift_s, EventKind::kVideo});
  }
  return schedule;
}

UpstreamSender::UpstreamSender(const testing::OnlineRig& rig, const Schedule& schedule)
    : rig_(rig),
      schedule_(schedule),
      bscan_(Encode(rig.BScan(0.0, 820, 616, 200))),
      frame_(Encode(rig.VideoFrame(0.0, schedule.videoWidth, schedule.videoHeight))) {}

std::shared_ptr<const Bytes> UpstreamSender::Restamped(const Bytes& encoded, double stamp_s) {
  // The header's 8 timestamp bytes (after version, type and name), as the codec writes them.
  constexpr std::size_t kStampOffset = 2 + 12 + 20;
  const Bytes stamp = Encode(StringMessage{"Stamp", stamp_s, ""});
  auto restamped = std::make_shared<Bytes>(encoded);
  std::copy_n(stamp.begin() + kStampOffset, 8, restamped->begin() + kStampOffset);
  return restamped;
}

Clock::time_point UpstreamSender::Send(std::size_t index, const Upstreams& servers) {
  const Event& event = schedule_.events[index];
  const double stamp_s = kEpoch_s + event.time_s;
  IgtlServer& server = *servers.tracking;
  if (event.kind != EventKind::kTracking) {
    auto encoded = Restamped(event.kind == EventKind::kBScan ? bscan_ : frame_, stamp_s);
    IgtlServer& to =
        event.kind == EventKind::kVideo && servers.video != nullptr ? *servers.video : server;
    const Clock::time_point sent = Clock::now();
    to.Broadcast(std::move(encoded));
    return sent;
  }
  // The shaft sweeps 200 mm and starts over every 2 s: stamps grow, poses stay in range.
  std::vector<Message> messages = rig_.TrackingSample(std::fmod(event.time_s, 2.0));
  Clock::time_point sent;
  for (Message& m : messages) {
    std::get<TransformMessage>(m).timestamp_s = stamp_s;
    // Encoded before the clock is read: the latency is the transport's and the bridge's.
    auto encoded = std::make_shared<const Bytes>(Encode(m));
    sent = Clock::now();
    server.Broadcast(std::move(encoded));
  }
  return sent;
}

ResultCollector::ResultCollector(const std::vector<std::uint16_t>& ports, ResultNames names,
                                 const Schedule& schedule)
    : names_(std::move(names)), arrivals_(schedule.events.size()) {
  for (std::size_t i = 0; i < schedule.events.size(); ++i) {
    if (!Counted(schedule, i)) continue;
    eventOfStamp_us_[StampKey_us(kEpoch_s + schedule.events[i].time_s)] = i;
    if (schedule.events[i].kind == EventKind::kVideo) frameEvents_.push_back(i);
  }
  for (const std::uint16_t port : ports) {
    clients_.push_back(std::make_unique<IgtlClient>(DownstreamOptions(port)));
    clients_.back()->Start();
  }
  // A thread per connection, each noting events of its own kinds only (results or frames).
  for (const auto& client : clients_) {
    threads_.emplace_back([this, c = client.get()] { Run(*c); });
  }
}

bool ResultCollector::WaitConnected() const {
  for (const auto& client : clients_) {
    if (!client->WaitConnected(std::chrono::seconds(20))) return false;
  }
  return true;
}

void ResultCollector::Run(IgtlClient& client) {
  while (!stopping_) {
    std::optional<Message> message = client.Pop(std::chrono::milliseconds(20));
    if (message) Note(*message, Clock::now());
  }
}

void ResultCollector::Note(const Message& message, Clock::time_point at) {
  const auto* text = std::get_if<StringMessage>(&message);
  const auto* transform = std::get_if<TransformMessage>(&message);
  const auto* image = std::get_if<ImageMessage>(&message);
  double stamp_s = 0.0;
  if (text && text->deviceName == names_.tracking) stamp_s = text->timestamp_s;
  if (transform && transform->deviceName == names_.tracking) stamp_s = transform->timestamp_s;
  if (image && image->deviceName == names_.video) stamp_s = image->timestamp_s;
  const auto found = eventOfStamp_us_.find(StampKey_us(stamp_s));
  if (found == eventOfStamp_us_.end() || arrivals_[found->second] != Clock::time_point{}) return;
  arrivals_[found->second] = at;
  ++matched_;
  if (image) PassOverFramesBefore(found->second);
}

void ResultCollector::PassOverFramesBefore(std::size_t event) {
  for (; nextFrame_ < frameEvents_.size() && frameEvents_[nextFrame_] <= event; ++nextFrame_) {
    if (arrivals_[frameEvents_[nextFrame_]] == Clock::time_point{}) ++superseded_;
  }
}

bool ResultCollector::WaitAnswered(std::size_t count, Clock::duration timeout) const {
  const auto deadline = Clock::now() + timeout;
  while (answered() < count) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return true;
}

void ResultCollector::Stop() {
  stopping_ = true;
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  for (const auto& client : clients_) client->Stop();
}

std::vector<Clock::time_point> SendPaced(const Schedule& schedule, UpstreamSender& sender,
                                         const Upstreams& servers) {
  std::vector<Clock::time_point> sent(schedule.events.size());
  const Clock::time_point start = Clock::now();
  for (std::size_t i = 0; i < schedule.events.size(); ++i) {
    const std::chrono::duration<double> offset(schedule.events[i].time_s);
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(offset));
    sent[i] = sender.Send(i, servers);
  }
  return sent;
}

Percentiles LatencyOf(const Schedule& schedule, EventKind kind,
                      const std::vector<Clock::time_point>& sent,
                      const std::vector<Clock::time_point>& arrivals) {
  Percentiles result;
  std::vector<double> latencies_us;
  for (std::size_t i = 0; i < schedule.events.size(); ++i) {
    if (schedule.events[i].kind != kind || !Counted(schedule, i)) continue;
    if (arrivals[i] == Clock::time_point{}) {
      ++result.dropped;
      continue;
    }
    latencies_us.push_back(
        std::chrono::duration<double, std::micro>(arrivals[i] - sent[i]).count());
  }
  if (latencies_us.empty()) return result;
  std::sort(latencies_us.begin(), latencies_us.end());
  const auto at = [&](double q) {
    return latencies_us[std::size_t(std::ceil(q * latencies_us.size())) - 1];
  };
  result.p50_us = at(0.5);
  result.p99_us = at(0.99);
  return result;
}

std::size_t CountedEvents(const Schedule& schedule, EventKind kind) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < schedule.events.size(); ++i) {
    if (schedule.events[i].kind == kind && Counted(schedule, i)) ++count;
  }
  return count;
}

}  // namespace emtrust::benchmarks
