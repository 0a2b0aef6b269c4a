// The host's VTK views under Xvfb with Mesa's software OpenGL (run it through
// `xvfb-run -a -s "-screen 0 1600x1200x24"` with LIBGL_ALWAYS_SOFTWARE=1):
//  - the 3D view of the live simulator's scene, a new 820 × 616 B-scan texture every frame,
//    against a render of an empty renderer of the same size in the same run (ratio);
//  - the video view showing a new 720 × 576 overlay every frame, in frames per second, against
//    the same empty render.
// Each frame goes as in the host: the model gets the image, DispatchChanges() calls the view's
// observers, and the event loop runs until the view has rendered; glFinish (WaitForCompletion)
// makes the software renderer's work count. Figures per frame: wall time and fps, the process's
// CPU time, and both as ratios to the empty render.
#include <QVTKOpenGLStereoWidget.h>
#include <benchmark/benchmark.h>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <chrono>
#include <ctime>

#include "ViewFeeds.h"
#include "Views/qSlicerEMTrustSceneView.h"
#include "Views/qSlicerEMTrustVideoView.h"

namespace emtrust {
namespace {

constexpr int kSceneWidth_px = 1000;
constexpr int kSceneHeight_px = 760;

void Show(QWidget* widget, int width, int height) {
  widget->resize(width, height);
  widget->show();
  if (!QTest::qWaitForWindowExposed(widget)) std::abort();
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
}

// Counts the renders of a window, so that a frame can wait for its own.
class RenderCounter {
 public:
  explicit RenderCounter(vtkRenderWindow* window) : window_(window) {
    command_->SetClientData(&renders_);
    command_->SetCallback(
        [](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<long*>(n); });
    window->AddObserver(vtkCommand::EndEvent, command_);
  }
  // Runs the event loop until the window has rendered once more, then waits for the GPU.
  void AwaitRender() {
    const long before = renders_;
    while (renders_ == before) QCoreApplication::processEvents();
    window_->WaitForCompletion();
  }

 private:
  vtkRenderWindow* window_;
  vtkNew<vtkCallbackCommand> command_;
  long renders_ = 0;
};

vtkRenderWindow* WindowOf(QWidget* view) {
  return view->findChild<QVTKOpenGLStereoWidget*>()->renderWindow();
}

// An empty renderer in a window of the given size, rendered and put on the screen as the views
// are: the baseline.
class EmptyView {
 public:
  EmptyView(int width, int height) : renders_(window_) {
    window_->SetMultiSamples(0);  // as the views
    widget_.setRenderWindow(window_);
    window_->AddRenderer(renderer_);
    Show(&widget_, width, height);
  }
  void Render() {
    QTimer::singleShot(0, &widget_, [this] { window_->Render(); });
    renders_.AwaitRender();
  }

 private:
  QVTKOpenGLStereoWidget widget_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  RenderCounter renders_;
};

// Two different images of one size, to alternate.
std::array<std::vector<std::uint8_t>, 2> TwoImages(std::size_t bytes) {
  std::array<std::vector<std::uint8_t>, 2> images;
  for (std::size_t k = 0; k < 2; ++k) {
    images[k].resize(bytes);
    for (std::size_t i = 0; i < bytes; ++i) images[k][i] = std::uint8_t((i * (k + 3)) >> 4);
  }
  return images;
}

// Wall time and the process's CPU time (every thread: Mesa's rasterizer threads do most of the
// work), summed over frames. On a shared machine the CPU ratio is the steadier figure: other
// processes' load stretches the wall time, not this process's CPU time.
struct Cost {
  double wall_s = 0.0;
  double cpu_s = 0.0;
  long frames = 0;

  template <typename Run>
  void Add(const Run& run) {
    const auto wall = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    run();
    cpu_s += double(std::clock() - cpu) / CLOCKS_PER_SEC;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    ++frames;
  }
  double WallPerFrame_s() const { return wall_s / double(frames); }
  double CpuPerFrame_s() const { return cpu_s / double(frames); }
};

template <typename Run>
Cost BaselineCost(const Run& run) {
  Cost cost;
  while (cost.frames < 20 || cost.wall_s < 0.5) cost.Add(run);
  return cost;
}

void ReportAgainst(benchmark::State& state, const Cost& baseline, const Cost& ours) {
  state.counters["vs_empty_render"] = ours.WallPerFrame_s() / baseline.WallPerFrame_s();
  state.counters["cpu_vs_empty_render"] = ours.CpuPerFrame_s() / baseline.CpuPerFrame_s();
  state.counters["empty_render_ms"] = baseline.WallPerFrame_s() * 1e3;
  state.counters["cpu_ms"] = ours.CpuPerFrame_s() * 1e3;
  state.counters["fps"] = 1.0 / ours.WallPerFrame_s();
}

void BM_SceneViewNewBScanEachFrame(benchmark::State& state) {
  EmptyView empty(kSceneWidth_px, kSceneHeight_px);
  const Cost baseline = BaselineCost([&] { empty.Render(); });

  testing::SimulatorFeed simulator("freehand", 1);
  qSlicerEMTrustSceneView view;
  view.setCameraModel(&*simulator.settings().camera);
  Show(&view, kSceneWidth_px, kSceneHeight_px);
  view.setSceneModel(&simulator.model());
  simulator.RunUntil(3.0);
  simulator.model().DispatchChanges();
  RenderCounter renders(WindowOf(&view));
  renders.AwaitRender();
  const NodeImage latest = *simulator.model().Node(outputs::kUltrasound)->image;
  const auto bscans = TwoImages(latest.pixels.size());
  SceneImage image;
  image.width = latest.width;
  image.height = latest.height;
  image.spacing_mm = latest.spacing_mm;
  image.imageToTracker = latest.imageToTracker;
  const std::unique_ptr<SceneSink> writer = simulator.model().NewWriter();
  std::size_t frame = 0;
  Cost ours;
  for (auto _ : state) {
    image.pixels = bscans[frame++ % 2].data();
    writer->SetImage(outputs::kUltrasound, image);
    ours.Add([&] {
      simulator.model().DispatchChanges();
      renders.AwaitRender();
    });
  }
  ReportAgainst(state, baseline, ours);
}
BENCHMARK(BM_SceneViewNewBScanEachFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VideoView720x576(benchmark::State& state) {
  const int width = 720;
  const int height = 576;
  EmptyView empty(width, height);
  const Cost baseline = BaselineCost([&] { empty.Render(); });

  SceneModel model;
  qSlicerEMTrustVideoView view;
  Show(&view, width, height);
  view.setSceneModel(&model);
  RenderCounter renders(WindowOf(&view));
  const auto frames = TwoImages(std::size_t(width) * height * 3);
  SceneImage image;
  image.format = PixelFormat::kRgb8;
  image.width = width;
  image.height = height;
  const std::unique_ptr<SceneSink> writer = model.NewWriter();
  std::size_t frame = 0;
  Cost ours;
  for (auto _ : state) {
    image.pixels = frames[frame++ % 2].data();
    writer->SetImage(outputs::kOverlay, image);
    ours.Add([&] {
      model.DispatchChanges();
      renders.AwaitRender();
    });
  }
  ReportAgainst(state, baseline, ours);
}
BENCHMARK(BM_VideoView720x576)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace emtrust

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication application(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
