// Hand-eye co-calibration on 20 stations: the closed form alone and with the joint refinement
// (goal: ≤ 50 ms), each with the ratio to OpenCV's calibrateHandEye (PARK) on the same stations
// timed in the same run. BM_HandEyeAccuracy reports the X accuracy against OpenCV's best
// method and the Cramér–Rao bound as counters; `--accuracy_table` prints the full tables.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <opencv2/calib3d.hpp>

#include "Core/Calibration/HandEyeCalibration.h"
#include "SecondsPerCall.h"
#include "Support/HandEyeAccuracy.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

// Timed baselines and figures: at least 20 calls and 0.1 s each.
template <typename Run>
double SecondsPerCall(const Run& run) {
  return benchmarks::SecondsPerCall(run, 0.1);
}

using Clock = std::chrono::steady_clock;

std::vector<HandEyeStation> BenchmarkStations(double maxRotation_deg) {
  testing::Random random(80);
  const testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);
  return setup.Stations(random, 20, RadFromDeg(maxRotation_deg), false);
}

// Times `run` under the benchmark loop, then OpenCV PARK on the same stations, and reports the
// ratio of the two as a counter.
template <typename Run>
void TimeAgainstPark(benchmark::State& state, const std::vector<HandEyeStation>& stations,
                     const Run& run) {
  const Clock::time_point start = Clock::now();
  for (auto _ : state) run();
  const double ours_s =
      std::chrono::duration<double>(Clock::now() - start).count() / state.iterations();
  const double park_s = SecondsPerCall(
      [&] { benchmark::DoNotOptimize(testing::OpenCvHandEye(stations, cv::CALIB_HAND_EYE_PARK)); });
  state.counters["opencv_park_ms"] = 1e3 * park_s;
  state.counters["time_ratio_to_park"] = ours_s / park_s;
}

void BM_HandEyeClosedForm(benchmark::State& state) {
  const auto stations = BenchmarkStations(static_cast<double>(state.range(0)));
  TimeAgainstPark(state, stations,
                  [&] { benchmark::DoNotOptimize(SolveHandEyeClosedForm(stations)); });
}
BENCHMARK(BM_HandEyeClosedForm)->Arg(60)->Arg(180)->Unit(benchmark::kMillisecond);

void BM_HandEyeClosedFormAndRefinement(benchmark::State& state) {
  const auto stations = BenchmarkStations(static_cast<double>(state.range(0)));
  TimeAgainstPark(state, stations, [&] { benchmark::DoNotOptimize(CalibrateHandEye(stations)); });
  state.counters["goal_ms"] = 50.0;
}
BENCHMARK(BM_HandEyeClosedFormAndRefinement)->Arg(60)->Arg(180)->Unit(benchmark::kMillisecond);

void BM_OpenCvParkBaseline(benchmark::State& state) {
  const auto stations = BenchmarkStations(static_cast<double>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(testing::OpenCvHandEye(stations, cv::CALIB_HAND_EYE_PARK));
  }
}
BENCHMARK(BM_OpenCvParkBaseline)->Arg(60)->Arg(180)->Unit(benchmark::kMillisecond);

testing::AccuracyStudy StudyFor(double maxRotation_deg) {
  testing::AccuracyStudy study;
  study.maxRotation_rad = RadFromDeg(maxRotation_deg);
  return study;
}

// Median X translation error (200 trials, paper noise, static transmitter): ours (kAuto, which
// takes the static model here), the best OpenCV method, their ratio, and the static-transmitter
// Cramér–Rao bound of the same trials. Wall time is not the point here.
void BM_HandEyeAccuracy(benchmark::State& state) {
  const testing::AccuracyStudy study = StudyFor(static_cast<double>(state.range(0)));
  for (auto _ : state) {
    const auto accuracies = testing::RunAccuracyStudy(study, testing::AllHandEyeMethods());
    const testing::MethodAccuracy& ours = accuracies.front();  // static transmitter (kAuto)
    const testing::MethodAccuracy& best = testing::BestOpenCv(accuracies);
    const testing::MethodAccuracy bound = testing::CramerRaoBound(study, TransmitterModel::kStatic);
    state.counters["ours_median_mm"] = ours.medianTranslation_mm;
    state.counters["best_opencv_median_mm"] = best.medianTranslation_mm;
    state.counters["ratio_to_best_opencv"] = ours.medianTranslation_mm / best.medianTranslation_mm;
    state.counters["bound_median_mm"] = bound.medianTranslation_mm;
    state.counters["ours_median_deg"] = ours.medianRotation_deg;
    state.counters["ours_nan"] = ours.nanCount;
    state.SetLabel("best OpenCV: " + best.name);
  }
}
BENCHMARK(BM_HandEyeAccuracy)->Arg(60)->Arg(180)->Iterations(1)->Unit(benchmark::kSecond);

void PrintAccuracyTables() {
  for (double maxRotation_deg : {60.0, 180.0}) {
    const testing::AccuracyStudy study = StudyFor(maxRotation_deg);
    auto table = testing::RunAccuracyStudy(study, testing::AllHandEyeMethods());
    table.push_back(testing::CramerRaoBound(study, TransmitterModel::kMoving));
    table.push_back(testing::CramerRaoBound(study, TransmitterModel::kStatic));
    std::cout << testing::FormatAccuracyTable(study, table) << "\n";
  }
}

}  // namespace
}  // namespace emtrust

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--accuracy_table") == 0) {
      emtrust::PrintAccuracyTables();
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
