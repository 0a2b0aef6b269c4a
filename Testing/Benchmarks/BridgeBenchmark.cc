// The real `emtrust run` bridge through real loopback sockets: an in-process upstream server
// (as PlusServer), the binary as a child process, an in-process downstream client.
//  - Latency from the broadcast of an upstream message to the downstream arrival of its result,
//    p50 and p99, for tracking at 250 Hz and for video frames at 25 fps (720×576, 1920×1080; and
//    1080p at 10 fps) among tracking and B-scans at 30 Hz; baseline in the same run: the same
//    messages from the upstream server straight to a client (one socket hop; the bridge has two,
//    hence the ratio to 2× the baseline).
//  - Memory growth of the bridge over a long run (200 000 samples, 3000 frames): none expected.
// Recovery after the upstream's return: BridgeRecoveryBenchmark.cc.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "BridgeSetup.h"
#include "BridgeTraffic.h"
#include "Pipeline/IgtlSceneSink.h"

namespace emtrust::benchmarks {
namespace {

using Process = testing::ChildProcess;

struct Measurement {
  Percentiles tracking;
  Percentiles video;
  std::size_t superseded = 0;  // frames the bridge did not draw: a newer one was waiting
  std::string bridgeDrops;     // the first line of run's standard error that reports drops
};

// Waits, bounded, until the bridge's server has taken our client: its UNKNOWN statuses (no
// stream received yet) then arrive.
void RequireBridgeServes(const ResultCollector& collector) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (collector.stats().receivedMessages == 0) {
    Require(Clock::now() < deadline, "emtrust run sends nothing downstream");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// How the traffic goes: on one socket each way, or, as the project's device sets serve it, the
// laparoscope's video from a PlusServer port of its own into `run`, and the Overlay out of a
// `run` port of its own (`run --upstream A --upstream B --listen 0 --listen 0`).
enum class Arrangement { kOneSocket, kVideoApart };

// The schedule sent at its pace; its results from the bridge or, without one, the upstream
// messages themselves straight from the upstream servers.
Measurement Measure(const Schedule& schedule, bool throughBridge,
                    Arrangement arrangement = Arrangement::kVideoApart) {
  auto upstream = StartUpstream(0);
  std::unique_ptr<IgtlServer> videoUpstream;
  std::vector<std::uint16_t> ports{upstream->port()};
  if (arrangement == Arrangement::kVideoApart) {
    videoUpstream = StartUpstream(0);
    ports.push_back(videoUpstream->port());
  }
  std::unique_ptr<Process> bridge;
  ResultNames names{"TipToEmTracker", "Video_Video"};
  if (throughBridge) {
    bridge = BridgeSetup::Get().StartBridge(ports, int(ports.size()));
    ports = bridge->Ports(ports.size());
    Require(!ports.empty() && ports.front() != 0,
            "emtrust run did not listen: " + bridge->Errors());
    names = {kStatusDeviceName, outputs::kOverlay};
  }
  ResultCollector collector(ports, names, schedule);
  Require(collector.WaitConnected() && ConnectedOnce(*upstream) &&
              (!videoUpstream || ConnectedOnce(*videoUpstream)),
          "no connection");
  if (bridge) RequireBridgeServes(collector);
  UpstreamSender sender(BridgeSetup::Get().rig(), schedule);
  const std::vector<Clock::time_point> sent =
      SendPaced(schedule, sender, {upstream.get(), videoUpstream.get()});
  collector.WaitAnswered(
      CountedEvents(schedule, EventKind::kTracking) + CountedEvents(schedule, EventKind::kVideo),
      std::chrono::seconds(5));
  collector.Stop();
  Measurement m;
  m.tracking = LatencyOf(schedule, EventKind::kTracking, sent, collector.arrivals());
  m.video = LatencyOf(schedule, EventKind::kVideo, sent, collector.arrivals());
  m.superseded = collector.superseded();
  if (bridge) m.bridgeDrops = FirstDropReport(*bridge);
  return m;
}

void ReportLatency(benchmark::State& state, const std::string& what, const Percentiles& bridge,
                   const Percentiles& direct) {
  benchmark::UserCounters& c = state.counters;
  c[what + "_p50_ratio"] = bridge.p50_us / (2 * direct.p50_us);
  c[what + "_p99_ratio"] = bridge.p99_us / (2 * direct.p99_us);
  c[what + "_bridge_p50_us"] = bridge.p50_us;
  c[what + "_bridge_p99_us"] = bridge.p99_us;
  c[what + "_direct_p50_us"] = direct.p50_us;
  c[what + "_direct_p99_us"] = direct.p99_us;
  c[what + "_bridge_dropped"] = double(bridge.dropped);
  c[what + "_direct_dropped"] = double(direct.dropped);
}

// Both measurements of `schedule`, the direct one first; false (the case skipped) on a failed
// set-up.
bool MeasureBoth(benchmark::State& state, const Schedule& schedule, Measurement* direct,
                 Measurement* bridge, Arrangement arrangement = Arrangement::kVideoApart) {
  try {
    for (auto _ : state) {
      *direct = Measure(schedule, false, arrangement);
      *bridge = Measure(schedule, true, arrangement);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
  state.counters["bridge_reported_drops"] = !bridge->bridgeDrops.empty();
  state.SetLabel(bridge->bridgeDrops);
  return true;
}

void BM_TrackingLatency(benchmark::State& state) {
  const Schedule schedule = RealTimeSchedule(8.4);  // 2000 samples after the warm-up
  Measurement direct, bridge;
  if (!MeasureBoth(state, schedule, &direct, &bridge, Arrangement::kOneSocket)) return;
  ReportLatency(state, "tracking", bridge.tracking, direct.tracking);
}
BENCHMARK(BM_TrackingLatency)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Video at Args' size and frame rate with B-scans at 30 Hz and tracking at 250 Hz: the frames'
// latency, and the tracking's among the frames. 1080p at 10 fps as well, a rate below
// saturation for machines slower than this one. The tracking's second baseline, in the same
// run: the same samples through the bridge without the images (`tracking_vs_alone_*`), which the
// video should not slow. In the arrangement of the project's device sets (the video on ports of
// its own, Arrangement::kVideoApart); BM_VideoLatencyOneSocket has everything on one socket
// each way, where a sample sent behind a frame waits for it on the wire.
void VideoLatency(benchmark::State& state, Arrangement arrangement) {
  const VideoStream video{int(state.range(0)), int(state.range(1)), double(state.range(2))};
  // 250 frames after the warm-up
  const double duration_s = 0.4 + 250 / video.framesPerSecond;
  const Schedule schedule = RealTimeSchedule(duration_s, video);
  Measurement direct, bridge, alone;
  if (!MeasureBoth(state, schedule, &direct, &bridge, arrangement)) return;
  try {
    alone = Measure(RealTimeSchedule(duration_s), true, arrangement);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  ReportLatency(state, "video", bridge.video, direct.video);
  ReportLatency(state, "tracking", bridge.tracking, direct.tracking);
  benchmark::UserCounters& c = state.counters;
  c["tracking_vs_alone_p50_ratio"] = bridge.tracking.p50_us / alone.tracking.p50_us;
  c["tracking_vs_alone_p99_ratio"] = bridge.tracking.p99_us / alone.tracking.p99_us;
  c["tracking_alone_p50_us"] = alone.tracking.p50_us;
  c["tracking_alone_p99_us"] = alone.tracking.p99_us;
  c["video_bridge_superseded"] = double(bridge.superseded);
}

void BM_VideoLatency(benchmark::State& state) { VideoLatency(state, Arrangement::kVideoApart); }
BENCHMARK(BM_VideoLatency)
    ->Args({720, 576, 25})
    ->Args({1920, 1080, 25})
    ->Args({1920, 1080, 10})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_VideoLatencyOneSocket(benchmark::State& state) {
  VideoLatency(state, Arrangement::kOneSocket);
}
BENCHMARK(BM_VideoLatencyOneSocket)
    ->Args({1920, 1080, 25})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// VmRSS of process `pid` in kB, 0 when it cannot be read.
double ResidentKilobytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string word;
  while (status >> word) {
    double kB = 0.0;
    if (word == "VmRSS:" && status >> kB) return kB;
  }
  return 0.0;
}

// Results outstanding at most: 32 samples are 160 messages each way, under the bridge's client
// queue (1024) and its server's per-client queue (256), so neither ever drops.
constexpr std::size_t kWindow = 32;

struct Growth {
  double warm_kB = 0.0;
  double end_kB = 0.0;
  double samples_per_s = 0.0;  // after the warm-up
  std::size_t dropped = 0;
  std::size_t superseded = 0;  // frames answered by a newer frame's Overlay
  std::string bridgeDrops;
};

// Sends as fast as the results come back, at most kWindow outstanding; VmRSS once the first
// 10 % of the events are through, and at the end.
Growth MeasureGrowth(const Schedule& schedule) {
  auto upstream = StartUpstream(0);
  auto bridge = BridgeSetup::Get().StartBridge(upstream->port());
  const std::uint16_t port = bridge->Port();
  Require(port != 0, "emtrust run did not listen: " + bridge->Errors());
  ResultCollector collector(port, {kStatusDeviceName, outputs::kOverlay}, schedule);
  Require(collector.WaitConnected() && ConnectedOnce(*upstream), "no connection");
  RequireBridgeServes(collector);
  UpstreamSender sender(BridgeSetup::Get().rig(), schedule);
  const std::size_t warmEnd = schedule.events.size() / 10;
  const auto bound = std::chrono::seconds(10);
  Growth growth;
  std::size_t sentResults = 0;
  std::size_t samplesAfterWarmup = 0;
  Clock::time_point warmAt;
  for (std::size_t i = 0; i < schedule.events.size(); ++i) {
    if (i == warmEnd) {
      Require(collector.WaitAnswered(sentResults, bound), "results lost in the warm-up");
      growth.warm_kB = ResidentKilobytes(bridge->pid());
      warmAt = Clock::now();
    }
    Require(collector.WaitAnswered(sentResults - std::min(sentResults, kWindow), bound),
            "the bridge stopped returning results");
    sender.Send(i, *upstream);
    const EventKind kind = schedule.events[i].kind;
    if (kind != EventKind::kBScan) ++sentResults;
    if (kind == EventKind::kTracking && i >= warmEnd) ++samplesAfterWarmup;
  }
  collector.WaitAnswered(sentResults, bound);
  const std::chrono::duration<double> elapsed = Clock::now() - warmAt;
  growth.end_kB = ResidentKilobytes(bridge->pid());
  growth.samples_per_s = samplesAfterWarmup / elapsed.count();
  growth.dropped = sentResults - collector.answered();
  growth.superseded = collector.superseded();
  collector.Stop();
  growth.bridgeDrops = FirstDropReport(*bridge);
  return growth;
}

// 200 000 tracking samples with 3000 720×576 frames and B-scans. No baseline: the figure is the
// bridge's own growth after its warm-up, expected to be none.
void BM_MemoryGrowthLongRun(benchmark::State& state) {
  const Schedule schedule = LongSchedule(200000, 3000);
  Growth growth;
  try {
    for (auto _ : state) growth = MeasureGrowth(schedule);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const double growth_kB = growth.end_kB - growth.warm_kB;
  benchmark::UserCounters& c = state.counters;
  c["rss_end_to_warm_ratio"] = growth.end_kB / growth.warm_kB;
  c["rss_warm_kB"] = growth.warm_kB;
  c["rss_end_kB"] = growth.end_kB;
  c["growth_kB"] = growth_kB;
  c["growth_per_100k_samples_kB"] = growth_kB / (0.9 * 200000 / 1e5);
  c["samples_per_s"] = growth.samples_per_s;
  c["dropped"] = double(growth.dropped);
  c["superseded_frames"] = double(growth.superseded);
  c["bridge_reported_drops"] = !growth.bridgeDrops.empty();
  state.SetLabel(growth.bridgeDrops);
}
BENCHMARK(BM_MemoryGrowthLongRun)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace emtrust::benchmarks

BENCHMARK_MAIN();
