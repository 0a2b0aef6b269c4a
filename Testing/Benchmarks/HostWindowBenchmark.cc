// EMTrustHost's whole window on the in-process simulator at its default rates (40 Hz EM, 60 Hz
// optical, 30 Hz B-scans, 25 fps video; paper protocol), under a display (run it under
// `xvfb-run -a -s "-screen 0 1920x1200x24"` with LIBGL_ALWAYS_SOFTWARE=1 for Mesa's software GL;
// not in CTest): how often each view is redrawn, as a ratio to the display's refresh rate (the
// most the window draws), whether every state update reached the plot and every upstream
// message the pipeline (goal: ≥ 25 redraws per second, none dropped), and the tracking's latency
// through the host — from the simulator's send stamp of an EM sample to its state in the scene
// model — with the video and B-scans flowing, against the same with a device set that serves
// the tracking only, run first (goal: p99 within 1 ms whatever the video does).
#include <QVTKOpenGLStereoWidget.h>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "Host/OnlineSession.h"
#include "Host/SimulatorCalibration.h"
#include "HostWindow.h"
#include "IO/Config/PlusConfiguration.h"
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

// The simulator's device set without its ImageNames: the same devices, the tracking served only.
std::string TrackingOnlyConfig(const QTemporaryDir& folder) {
  std::ifstream in(DefaultSimulatorConfig());
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::size_t from = xml.find("<ImageNames>");
  const std::size_t to = xml.find("</ImageNames>");
  if (from != std::string::npos && to != std::string::npos) {
    xml.erase(from, to + std::string("</ImageNames>").size() - from);
  }
  const std::string path = folder.filePath("TrackingOnly.xml").toStdString();
  std::ofstream(path) << xml;
  return path;
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, std::size_t(fraction * values.size()))];
}

// Latency of each EM sample's state the window's dispatches saw (a sample of all of them: each
// dispatch sees the newest): its commit time in the model less its send stamp.
class TrackingLatency {
 public:
  explicit TrackingLatency(SceneModel& model)
      : emOffset_s_(SimulatorCalibration(DefaultSimulatorConfig())
                        .DeviceTimeOffset_s("EmTrackerDevice")
                        .value_or(0.0)) {
    model.Observe(scene::kStatus, [this](const SceneNode& node) {
      if (node.state != TrustState::kOk && node.state != TrustState::kDistorted) return;
      if (recording_)
        latencies_ms_.push_back(1e3 * (node.updatedAt_s - (node.time_s - emOffset_s_)));
    });
  }
  void Start() { recording_ = true; }
  double p50_ms() const { return Percentile(latencies_ms_, 0.5); }
  double p99_ms() const { return Percentile(latencies_ms_, 0.99); }
  std::size_t count() const { return latencies_ms_.size(); }

 private:
  double emOffset_s_;
  bool recording_ = false;
  std::vector<double> latencies_ms_;
};

double trackingOnlyP99_ms = 0.0;  // of the first case, for the second's ratio

void BM_TrackingOnlyOnTheSimulator(benchmark::State& state) {
  QTemporaryDir folder;
  host::HostArguments arguments;
  UpstreamSpec simulator;
  simulator.kind = UpstreamSpec::Kind::kSimulator;
  simulator.config = TrackingOnlyConfig(folder);
  arguments.upstream = simulator;
  HostWindow window(arguments);
  window.show();
  TrackingLatency latency(window.model());
  RunEventsFor(3000);
  latency.Start();
  for (auto _ : state) RunEventsFor(10000);
  window.session().Disconnect();
  trackingOnlyP99_ms = latency.p99_ms();
  state.counters["tracking_p50_ms"] = latency.p50_ms();
  state.counters["tracking_p99_ms"] = latency.p99_ms();
  state.counters["tracking_samples_seen"] = double(latency.count());
}
BENCHMARK(BM_TrackingOnlyOnTheSimulator)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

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
  TrackingLatency latency(window.model());
  const auto* video = window.findChild<qSlicerEMTrustVideoView*>();
  const auto* scene = window.findChild<qSlicerEMTrustSceneView*>();
  RunEventsFor(3000);  // the first frames size every buffer
  const std::uint64_t video0 = video->renders();
  const std::uint64_t scene0 = scene->renders();
  const std::uint64_t dispatches0 = window.dispatches();
  QElapsedTimer clock;
  clock.start();
  latency.Start();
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
  state.counters["tracking_p50_ms"] = latency.p50_ms();
  state.counters["tracking_p99_ms"] = latency.p99_ms();
  state.counters["tracking_p99_vs_tracking_only"] = latency.p99_ms() / trackingOnlyP99_ms;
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
