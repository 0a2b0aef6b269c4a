// Simulation speed of the trackers (no images) as a multiple of real time: one freehand second
// (60 optical and 40 EM samples, plate and rod in the field part of the time) per iteration.
// Goal: ≥ 50x real time on one core. Baseline, measured in the same run: the bare EM pose solve
// of the two sensors for one EM sample with a plate and a rod, so the ratio says what the rest
// of the world (scenario, truth, noise, clocks) adds.
#include <benchmark/benchmark.h>

#include "Simulation/EmField/MeasuredPose.h"
#include "Simulation/World/ScenarioGeometry.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

void BM_BareEmSolveBaseline(benchmark::State& state) {
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario("freehand", config, 1, 60.0));
  SceneState scene = world.Scene(18.0);  // plate and rod present
  scene.plate = true;
  const WorldTruth truth = world.TruthOf(scene, 18.0);
  const EmFieldScene field = world.FieldOf(scene);
  for (auto _ : state) {
    benchmark::DoNotOptimize(MeasuredPose(truth.shaftToEmTracker, field));
    benchmark::DoNotOptimize(MeasuredPose(truth.tipToEmTracker, field));
  }
}
BENCHMARK(BM_BareEmSolveBaseline);

void BM_FreehandTrackingPerSecond(benchmark::State& state) {
  const WorldConfig config = DefaultWorldConfig();
  const double duration_s = 60.0;
  const World world(config, MakeScenario("freehand", config, 1, duration_s));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SimulateTracking(world, seed++));
  }
  // Iterations are 60 s of recording; report per simulated second.
  state.counters["simulated_s_per_s"] =
      benchmark::Counter(duration_s * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FreehandTrackingPerSecond)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust::world

BENCHMARK_MAIN();
