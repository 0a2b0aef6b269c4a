// The whole chain for 20 minutes of the simulator's time (SoakChain.h): `emtrust devices` (the
// paper protocol, with video) → `emtrust run --record` → a downstream client. No baseline
// beside it: the figures are the chain's own, each against itself — resident memory at the end
// over once warm, EM samples dropped, what was sent against what was recorded, and the p99
// latency of the last minute over the first's.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>

#include "SoakChain.h"

namespace emtrust::testing {
namespace {

void BM_Soak(benchmark::State& state) {
  SoakOptions options;
  options.emtrust = EMTRUST_EXECUTABLE;
  options.deviceSet = EMTRUST_SIMULATOR_CONFIG;
  options.folder = std::filesystem::temp_directory_path() /
                   ("emtrust_soak_benchmark_" + std::to_string(getpid()));
  options.simulated_s = double(state.range(0));
  options.speed = double(state.range(1)) / 10.0;
  // Every frame is recorded: at these sizes 20 minutes take about 5 GB of disk.
  options.videoWidth = 240;
  options.videoHeight = 192;
  options.bscanWidth = 205;
  options.bscanHeight = 154;
  SoakResult r;
  try {
    for (auto _ : state) r = RunSoak(options);
  } catch (const std::exception& e) {
    std::filesystem::remove_all(options.folder);
    state.SkipWithError(e.what());
    return;
  }
  std::filesystem::remove_all(options.folder);
  // What went to run (the devices send from their start, run connects a moment later).
  auto sent = [&](const char* name) {
    return r.delivered.count(name) ? double(r.delivered.at(name)) : 0.0;
  };
  benchmark::UserCounters& c = state.counters;
  c["run_rss_end_to_warm_ratio"] = r.runEnd.resident_kB / r.runWarm.resident_kB;
  c["run_rss_warm_kB"] = r.runWarm.resident_kB;
  c["run_rss_end_kB"] = r.runEnd.resident_kB;
  c["run_anon_end_to_warm_ratio"] = r.runEnd.anonymous_kB / r.runWarm.anonymous_kB;
  c["run_anon_warm_kB"] = r.runWarm.anonymous_kB;
  c["devices_rss_end_to_warm_ratio"] = r.devicesEnd.resident_kB / r.devicesWarm.resident_kB;
  c["devices_anon_end_to_warm_ratio"] = r.devicesEnd.anonymous_kB / r.devicesWarm.anonymous_kB;
  c["em_sent"] = sent("ShaftToEmTracker");
  c["em_dropped"] = double(r.emDropped);
  c["em_recorded_missing"] = sent("ShaftToEmTracker") - double(r.emRecorded);
  c["video_recorded_missing"] = sent("Video_Video") - double(r.videoRecorded);
  c["bscans_recorded_missing"] = sent("Image_Image") - double(r.bscansRecorded);
  c["overlays"] = double(r.overlays);
  c["p99_last_to_first_ratio"] = r.last.p99_ms / r.first.p99_ms;
  c["p99_first_ms"] = r.first.p99_ms;
  c["p99_last_ms"] = r.last.p99_ms;
  c["p50_first_ms"] = r.first.p50_ms;
  c["p50_last_ms"] = r.last.p50_ms;
  c["problems"] = r.problems.empty() ? 0.0 : 1.0;
  if (!r.problems.empty()) std::fprintf(stderr, "%s", r.problems.c_str());
}
// 20 minutes of the simulator's time at twice real time (10 minutes), as Args: seconds, speed×10.
BENCHMARK(BM_Soak)->Args({1200, 20})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace emtrust::testing

BENCHMARK_MAIN();
