// EMTrustHost's whole window on the in-process simulator at its default rates (40 Hz EM, 60 Hz
// optical, 30 Hz B-scans, 25 fps video; paper protocol), under a display (run it under
// `xvfb-run -a -s "-screen 0 1920x1200x24"` with LIBGL_ALWAYS_SOFTWARE=1 for Mesa's software GL;
// not in CTest): how often each view is redrawn, as a ratio to the display's refresh rate (the
// most the window draws), and whether every state update reached the plot and every upstream
// message the pipeline (goal: ≥ 25 redraws per second, none dropped).
#include <QVTKOpenGLStereoWidget.h>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTimer>

#include "Host/OnlineSession.h"
#include "HostWindow.h"
#include "Scene/SceneModel.h"
#include "Views/qSlicerEMTrustSceneView.h"
#include "Views/qSlicerEMTrustVideoView.h"
#include "qSlicerEMTrustResources.h"

namespace emtrust {
namespace {

void RunEventsFor(int milliseconds) {
  QEventLoop loop;
  QTimer::singleShot(milliseconds, &loop, &QEventLoop::quit);
  loop.exec();
}

void BM_WindowOnTheSimulator(benchmark::State& state) {
  host::HostArguments arguments;
  UpstreamSpec simulator;
  simulator.kind = UpstreamSpec::Kind::kSimulator;
  arguments.upstream = simulator;
  HostWindow window(arguments);
  window.show();
  std::uint64_t plotted = 0;
  window.model().ObserveHistory(
      [&plotted](const std::vector<DistrustSample>& samples) { plotted += samples.size(); });
  const auto* video = window.findChild<qSlicerEMTrustVideoView*>();
  const auto* scene = window.findChild<qSlicerEMTrustSceneView*>();
  RunEventsFor(3000);  // the first frames size every buffer
  const std::uint64_t video0 = video->renders();
  const std::uint64_t scene0 = scene->renders();
  const std::uint64_t dispatches0 = window.dispatches();
  QElapsedTimer clock;
  clock.start();
  for (auto _ : state) RunEventsFor(10000);
  const double elapsed_s = clock.elapsed() / 1000.0;
  window.session().Disconnect();
  window.model().DispatchChanges();
  const SessionStatus status = window.session().status();
  const double display_Hz = window.screen()->refreshRate();
  const double videoRate = double(video->renders() - video0) / elapsed_s;
  const double sceneRate = double(scene->renders() - scene0) / elapsed_s;
  state.counters["display_Hz"] = display_Hz;
  state.counters["video_redraws_per_s"] = videoRate;
  state.counters["scene_redraws_per_s"] = sceneRate;
  state.counters["dispatches_per_s"] = double(window.dispatches() - dispatches0) / elapsed_s;
  state.counters["video_ratio_to_display"] = videoRate / display_Hz;
  state.counters["scene_ratio_to_display"] = sceneRate / display_Hz;
  state.counters["em_samples"] = double(status.evaluatedSamples);
  state.counters["states_not_plotted"] =
      double(window.model().Node(scene::kStatus)->updates) - double(plotted);
  state.counters["upstream_dropped"] = double(status.droppedMessages);
  state.counters["frames_superseded"] = double(status.supersededImages);
}
BENCHMARK(BM_WindowOnTheSimulator)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace emtrust

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication application(argc, argv);
  qSlicerEMTrustInitResources();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
