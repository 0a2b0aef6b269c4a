// Simulation speed with images as a multiple of real time: the live simulator (every device at
// its rate: 60 Hz optical, 40 Hz EM, 30 Hz B-scans of 820 × 616, 25 fps laparoscope video of
// 720 × 576) over freehand, one simulated second per iteration, on one core. Goal: ≥ 5x real
// time. Baseline, measured in the same run: the same source's tracking alone (the two trackers'
// samples of that second, no images), so the ratio says what rendering costs.
#include <benchmark/benchmark.h>

#include <cmath>

#include "Simulation/Live/SimulatorSource.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

// Pulls the source's samples of the next simulated second.
void OneSecond(SimulatorSource& source, double* next_s) {
  *next_s += 1.0;
  while (source.Next()->timestamp_s < *next_s) {
  }
}

void BM_TrackingOnlyBaseline(benchmark::State& state) {
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario("freehand", config, 1, 60.0));
  Random opticalJitter = MakeRandom(1, RandomStream::kOpticalJitter);
  Random emJitter = MakeRandom(1, RandomStream::kEmJitter);
  Random noise = MakeRandom(1, RandomStream::kEmNoise);
  long optical = 0;
  long em = 0;
  for (auto _ : state) {
    for (int i = 0; i < 60; ++i) {
      SampleTime time = NthSampleTime(config.opticalClock, optical++, opticalJitter);
      time.true_s = std::fmod(time.true_s, world.duration_s());
      benchmark::DoNotOptimize(MeasureOptical(world, time, noise));
    }
    for (int i = 0; i < 40; ++i) {
      SampleTime time = NthSampleTime(config.emClock, em++, emJitter);
      time.true_s = std::fmod(time.true_s, world.duration_s());
      benchmark::DoNotOptimize(MeasureEmSample(world, time, noise));
    }
  }
  state.counters["x_real_time"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackingOnlyBaseline)->Unit(benchmark::kMillisecond);

void BM_LiveSimulatorWithImages(benchmark::State& state) {
  SimulatorSource source(DefaultWorldConfig(), "freehand", 1);
  double next_s = 0.0;
  for (auto _ : state) OneSecond(source, &next_s);
  state.counters["x_real_time"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LiveSimulatorWithImages)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust::world

BENCHMARK_MAIN();
