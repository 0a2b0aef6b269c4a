// Temporal calibration of PLUS's 5000-frame water-tank tracker buffer against itself shifted by
// 0.1 s (goal: ≤ 0.2 s). Baseline, measured in the same run: the same search done in one pass
// at 1 ms over the whole ±0.5 s range, which the coarse-then-fine search replaces.
#include <benchmark/benchmark.h>

#include "Core/Temporal/TemporalCalibration.h"
#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/RecordingSignal.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

struct TrackerBufferSignals {
  bool found = false;
  MotionSignal fixed;
  MotionSignal moving;
};

const TrackerBufferSignals& Signals() {
  static const TrackerBufferSignals signals = [] {
    TrackerBufferSignals s;
    const std::string path =
        testing::FindPlusDataFile("WaterTankBottomTranslationTrackerBuffer.igs.mha");
    if (path.empty()) return s;
    int skipped = 0;
    s.fixed = TransformSignalOf(ReadSequence(path), path, "ProbeToReference", &skipped);
    s.moving = s.fixed;
    for (double& time_s : s.moving.time_s) time_s += 0.1;
    s.found = true;
    return s;
  }();
  return signals;
}

void Calibrate(benchmark::State& state, const TemporalCalibrationOptions& options) {
  const TrackerBufferSignals& signals = Signals();
  if (!signals.found) {
    state.SkipWithError(
        testing::PlusDataMissingMessage("WaterTankBottomTranslationTrackerBuffer.igs.mha").c_str());
    return;
  }
  TemporalCalibrationResult result;
  for (auto _ : state) {
    result = CalibrateTemporal(signals.fixed, signals.moving, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["lag_ms"] = 1e3 * result.movingLag_s;
  state.counters["samples"] = result.movingSamples;
}

void BM_TemporalCoarseThenFine(benchmark::State& state) { Calibrate(state, {}); }
BENCHMARK(BM_TemporalCoarseThenFine)->Unit(benchmark::kMillisecond);

void BM_TemporalExhaustiveBaseline(benchmark::State& state) {
  TemporalCalibrationOptions exhaustive;
  exhaustive.coarseStep_s = exhaustive.resolution_s;
  Calibrate(state, exhaustive);
}
BENCHMARK(BM_TemporalExhaustiveBaseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
