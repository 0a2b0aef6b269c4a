#pragma once

#include <benchmark/benchmark.h>

#include <chrono>

namespace emtrust::benchmarks {

// Mean wall seconds per call of `run`, over at least 20 calls and `minimum_s`: for a baseline
// timed inside a Google Benchmark case, so that case can report the ratio of the two measured
// in the same run.
template <typename Run>
double SecondsPerCall(const Run& run, double minimum_s) {
  using Clock = std::chrono::steady_clock;
  int calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed_s = 0.0;
  while (calls < 20 || elapsed_s < minimum_s) {
    run();
    ++calls;
    elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return elapsed_s / calls;
}

// Mean wall seconds per iteration of `run` in the case's own loop, for the ratio to a baseline
// timed beside it with SecondsPerCall.
template <typename Run>
double SecondsPerIteration(benchmark::State& state, const Run& run) {
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
         double(state.iterations());
}

}  // namespace emtrust::benchmarks
