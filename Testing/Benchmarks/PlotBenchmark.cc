// The distrust plot at 40 Hz of EM samples (QT_QPA_PLATFORM=offscreen): the cost of one appended
// sample, which draws only its own segment into the plot's ring image, against a full redraw of
// the window's history (30 s, 1200 samples, as a change of scale draws it), measured in the same
// run; and a repaint of the widget (composing the ring with the axes) against the same baseline.
// Goal: a sample costs a small fraction of a redraw (ratio well under 1/100), whatever the window.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <chrono>
#include <cmath>
#include <vector>

#include "Scene/DistrustHistory.h"
#include "SecondsPerCall.h"
#include "qSlicerEMTrustDistrustPlotWidget.h"

namespace emtrust {
namespace {

constexpr double kSample_s = 0.025;  // 40 Hz

// A distrust that rises over the threshold and back every 10 s, with the simulator's tip error.
DistrustSample SampleAt(long index) {
  DistrustSample sample;
  sample.time_s = index * kSample_s;
  sample.distrust = 1.0 + 0.8 * std::sin(sample.time_s * 0.6);
  sample.translation_mm = 0.7 * sample.distrust;
  sample.rotation_deg = 0.1 * sample.distrust;
  sample.tipError_mm = 2.0 * sample.distrust + 0.2;
  sample.state = sample.distrust > 1.0 ? TrustState::kDistorted : TrustState::kOk;
  return sample;
}

// A plot of `width` × `height` whose window is full of samples; `next` is the next index.
struct FullPlot {
  FullPlot(int width, int height) {
    plot.resize(width, height);
    plot.setThreshold(1.0);
    plot.show();
    QApplication::processEvents();
    std::vector<DistrustSample> window;
    for (; next * kSample_s < plot.timeWindow_s(); ++next) window.push_back(SampleAt(next));
    plot.appendSamples(window);
  }
  // Draws the whole window again, as a change of the threshold (the axis' scale) does.
  void RedrawAll() {
    toggle = !toggle;
    plot.setThreshold(toggle ? 1.0 + 1e-9 : 1.0);
  }

  qSlicerEMTrustDistrustPlotWidget plot;
  long next = 0;
  bool toggle = false;
};

template <typename Ours, typename Baseline>
void AgainstFullRedraw(benchmark::State& state, const char* counter, const Ours& ours,
                       const Baseline& baseline) {
  const double baseline_s = benchmarks::SecondsPerCall(baseline, 0.3);
  const double ours_s = benchmarks::SecondsPerIteration(state, ours);
  state.counters[counter] = ours_s / baseline_s;
  state.counters["full_redraw_us"] = baseline_s * 1e6;
}

void BM_AppendOneSample(benchmark::State& state) {
  FullPlot full(int(state.range(0)), int(state.range(1)));
  std::vector<DistrustSample> one(1);
  AgainstFullRedraw(
      state, "ratio_to_full_redraw",
      [&] {
        one[0] = SampleAt(full.next++);
        full.plot.appendSamples(one);
      },
      [&] { full.RedrawAll(); });
  state.counters["samples_kept"] = double(full.plot.sampleCount());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AppendOneSample)->Args({800, 300})->Args({1600, 400})->Unit(benchmark::kMicrosecond);

void BM_Repaint(benchmark::State& state) {
  FullPlot full(int(state.range(0)), int(state.range(1)));
  QImage target(full.plot.size(), QImage::Format_ARGB32_Premultiplied);
  AgainstFullRedraw(
      state, "ratio_to_full_redraw", [&] { full.plot.render(&target); }, [&] { full.RedrawAll(); });
}
BENCHMARK(BM_Repaint)->Args({800, 300})->Args({1600, 400})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace emtrust

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
