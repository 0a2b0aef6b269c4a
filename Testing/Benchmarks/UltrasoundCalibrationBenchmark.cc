// Single-wall ultrasound calibration on 40 membrane views (the figure) and on 400
// frames (40 views held for 10 frames, as a recording gives them), with the paper's EM noise.
// Baseline, measured in the same run on the same observations: the plain linear start (one
// SVD of the lifted system), which the robust start and the Ceres refinement build on.
#include <benchmark/benchmark.h>

#include "Core/Calibration/SingleWallCalibration.h"
#include "Support/SyntheticSingleWall.h"

namespace emtrust {
namespace {

struct Data {
  testing::SingleWallSetup setup;
  std::vector<SingleWallObservation> observations;
};

Data MakeData(int framesPerView) {
  testing::Random random(1);
  Data data;
  data.setup = testing::SingleWallSetup::Make(random);
  data.observations = data.setup.Observations(random, 40, framesPerView, kPaperEmNoise, 0.5);
  return data;
}

void BM_LinearStart(benchmark::State& state) {
  const Data data = MakeData(static_cast<int>(state.range(0)));
  std::string reason;
  for (auto _ : state) benchmark::DoNotOptimize(InitialiseSingleWall(data.observations, &reason));
  state.counters["observations"] = static_cast<double>(data.observations.size());
}

void BM_CalibrateSingleWall(benchmark::State& state) {
  const Data data = MakeData(static_cast<int>(state.range(0)));
  SingleWallOptions options;
  options.maximumCornerUncertainty_mm = 1e9;  // 40 single frames are too few to be accepted
  SingleWallResult result;
  for (auto _ : state) {
    result = CalibrateSingleWall(data.observations, data.setup.imageSize_px, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["observations"] = static_cast<double>(data.observations.size());
  state.counters["residualRms_mm"] = result.residualRms_mm;
  state.counters["cornerUncertainty_mm"] = result.cornerUncertainty_mm;
}

BENCHMARK(BM_LinearStart)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateSingleWall)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
