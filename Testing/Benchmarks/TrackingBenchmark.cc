// Per-EM-sample cost of the online detection: look the optical poses up at the sample's time,
// compute the distrust (eq. 1–2), correct the tip (eq. 3–4). Goal: ≤ 0.5 µs and no allocation.
// Baseline, measured in the same run: the five rigid products of the bare loop of eq. 1, so the
// ratio says what the time alignment and the correction add.
#include <benchmark/benchmark.h>

#include "Core/Tracking/Distrust.h"
#include "Core/Tracking/DistrustMonitor.h"
#include "Support/AllocationCounter.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

struct Fixture {
  testing::Random random{70};
  testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);
  std::vector<HandEyeStation> stations = setup.Stations(random, 256, 1.0, false);
};

void BM_BareLoopBaseline(benchmark::State& state) {
  Fixture f;
  std::size_t i = 0;
  for (auto _ : state) {
    const HandEyeStation& s = f.stations[i++ & 255];
    benchmark::DoNotOptimize(
        DistrustOfLoop(DistrustLoop(f.setup.shaftToShaftBody, f.setup.emTrackerToEmBody,
                                    s.shaftBodyToTracker, s.emBodyToTracker, s.shaftToEmTracker)));
  }
}
BENCHMARK(BM_BareLoopBaseline);

void BM_DistrustAndCorrectionPerEmSample(benchmark::State& state) {
  Fixture f;
  DistrustSettings settings;
  settings.shaftToShaftBody = f.setup.shaftToShaftBody;
  settings.emTrackerToEmBody = f.setup.emTrackerToEmBody;
  settings.threshold = 5.0;
  settings.redundancyMethod = static_cast<RedundancyMethod>(state.range(0));
  DistrustMonitor monitor(settings, 512);
  SampleResult result;
  std::size_t i = 0;
  double time_s = 0.0;
  const std::size_t allocationsBefore = testing::AllocationCount();
  for (auto _ : state) {
    // One optical sample per EM sample (60 Hz vs 40 Hz in the paper: about one each).
    const HandEyeStation& s = f.stations[i++ & 255];
    time_s += 1.0 / 60.0;
    monitor.AddShaftBodyToTracker(time_s, s.shaftBodyToTracker, TransformStatus::kOk);
    monitor.AddEmBodyToTracker(time_s, s.emBodyToTracker, TransformStatus::kOk);
    const Rigid3 tip = s.shaftToEmTracker * f.setup.tipToShaft;
    monitor.Evaluate(time_s - 0.008, s.shaftToEmTracker, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);
    benchmark::DoNotOptimize(result);
  }
  state.counters["allocations_per_sample"] = benchmark::Counter(
      double(testing::AllocationCount() - allocationsBefore) / double(state.iterations()));
  state.SetLabel(ToString(settings.redundancyMethod));
}
BENCHMARK(BM_DistrustAndCorrectionPerEmSample)->Arg(0)->Arg(1);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
