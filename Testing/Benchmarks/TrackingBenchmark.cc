// Per-EM-sample cost of the online detection: look the optical poses up at the sample's time,
// compute the distrust (eq. 1–2), correct the tip (eq. 3–4). Goal: ≤ 0.5 µs and no allocation.
// Baseline, measured in the same run: the five rigid products of the bare loop of eq. 1, so the
// ratio says what the time alignment and the correction add.
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <vector>

#include "Core/Tracking/Distrust.h"
#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "Support/AllocationCounter.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

struct Fixture {
  testing::Random random{70};
  testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);
  std::vector<HandEyeStation> stations = setup.Stations(random, 256, 1.0, false);

  DistrustSettings Settings() const {
    DistrustSettings settings;
    settings.shaftToShaftBody = setup.shaftToShaftBody;
    settings.emTrackerToEmBody = setup.emTrackerToEmBody;
    settings.threshold = 5.0;
    return settings;
  }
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
  DistrustSettings settings = f.Settings();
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

// The same with the bending model (issues 14 and 21): the distrust monitor, then the tip
// estimator — the global search of the raw and the redundancy-corrected tip, the fused tip, its
// σ and the tip's distrust. Goal: ≤ 10 µs per sample in the worst case on one core, no
// allocation. Arg 0: the transducer held at one station, each sample near the model (the usual
// case); arg 1: the optical poses interpolated between unrelated stations, so that every sample
// is far from the model and no start near it (the worst case).
struct BendingFixture {
  Fixture f;
  TipEstimatorSettings tip;
  std::vector<Rigid3> tipToShaft;

  BendingFixture() {
    tip.fit.model.bendBaseToShaft.translation() = Eigen::Vector3d(5.85, 0.0, 10.0);
    tip.fit.model.tipToBendEnd.translation() = Eigen::Vector3d(-5.85, 0.0, 8.0);
    tip.fit.model.length_mm = 30.0;
    tip.fit.minimum = {RadFromDeg(-70.0), RadFromDeg(-70.0)};
    tip.fit.maximum = {RadFromDeg(70.0), RadFromDeg(70.0)};
    for (int k = 0; k < 256; ++k) {
      const Bending bending{RadFromDeg(60.0) * std::sin(0.05 * k),
                            RadFromDeg(60.0) * std::cos(0.03 * k)};
      tipToShaft.push_back(
          testing::Perturb(f.random, TipToShaftOf(tip.fit.model, bending), f.setup.emNoise));
    }
  }
};

// Runs the monitor on sample `k` and `estimate` on its result.
template <typename Estimate>
void RunBendingBenchmark(benchmark::State& state, Estimate estimate) {
  BendingFixture b;
  DistrustMonitor monitor(b.f.Settings(), 512);
  SampleResult result;
  std::size_t i = 0;
  double time_s = 0.0;
  const std::size_t allocationsBefore = testing::AllocationCount();
  for (auto _ : state) {
    const std::size_t k = i++ & 255;
    const HandEyeStation& s = b.f.stations[state.range(0) == 0 ? 0 : k];
    time_s += 1.0 / 60.0;
    monitor.AddShaftBodyToTracker(time_s, s.shaftBodyToTracker, TransformStatus::kOk);
    monitor.AddEmBodyToTracker(time_s, s.emBodyToTracker, TransformStatus::kOk);
    const Rigid3 tip = s.shaftToEmTracker * b.tipToShaft[k];
    monitor.Evaluate(time_s - 0.008, s.shaftToEmTracker, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);
    estimate(b.tip, &result);
    benchmark::DoNotOptimize(result);
  }
  state.counters["allocations_per_sample"] = benchmark::Counter(
      double(testing::AllocationCount() - allocationsBefore) / double(state.iterations()));
  state.SetLabel(state.range(0) == 0 ? "held, near the model" : "every sample far");
}

void BM_WithBendingModelPerEmSample(benchmark::State& state) {
  std::optional<TipEstimator> estimator;
  RunBendingBenchmark(state, [&](const TipEstimatorSettings& settings, SampleResult* result) {
    if (!estimator) estimator.emplace(settings);
    estimator->Update(result);
  });
}
BENCHMARK(BM_WithBendingModelPerEmSample)->Arg(0)->Arg(1);

// Baseline for the ratio: what the estimator cost before its global search (issue 14), the local
// Gauss–Newton step of the raw tip from the previous sample's bending and of the redundancy
// tip from the raw one's, held near the model.
void BM_LocalBendingFitBaseline(benchmark::State& state) {
  Bending previous;
  RunBendingBenchmark(state, [&](const TipEstimatorSettings& settings, SampleResult* result) {
    TipModelFit raw, redundancy;
    FitTipModel(settings.fit, result->shaftCalibratedToTracker, result->tipToTracker, previous,
                &raw);
    FitTipModel(settings.fit, result->shaftCalibratedToTracker, result->tipRedundToTracker,
                raw.bending, &redundancy);
    previous = raw.bending;
    benchmark::DoNotOptimize(redundancy);
  });
}
BENCHMARK(BM_LocalBendingFitBaseline)->Arg(0);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
