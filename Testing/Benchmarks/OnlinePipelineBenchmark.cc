// Online pipeline cost in-process: per tracking sample (five transforms: two optical bodies,
// the laparoscope, two EM sensors) against the bare DistrustMonitor per sample; the same with a
// host's UI attached (the scene model as the sink, read by another thread at 60 Hz as the host's
// widgets read it) against the pipeline without it; and per video frame with the overlay drawn
// (720×576 PAL and 1920×1080) against a memcpy of the frame.
// Goal for the tracking path: ≥ 100 000 samples/s on one core.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstring>
#include <thread>

#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "SecondsPerCall.h"

namespace emtrust {
namespace {

class NullScene : public SceneSink {
 public:
  void SetTransform(std::string_view, const Rigid3&, double) override {}
  void SetScalar(std::string_view, double, double) override {}
  void SetState(TrustState, std::string_view, double) override {}
  void SetImage(std::string_view, const SceneImage&) override {}
};

std::vector<std::vector<Message>> Samples(const testing::OnlineRig& rig, int count) {
  std::vector<std::vector<Message>> samples;
  for (int i = 0; i < count; ++i) samples.push_back(rig.TrackingSample(i * 0.004));
  return samples;
}

void BM_BareDistrustMonitorPerSampleBaseline(benchmark::State& state) {
  testing::OnlineRig rig;
  DistrustMonitor monitor(rig.settings.distrust);
  const auto samples = Samples(rig, 1024);
  SampleResult result;
  double t = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = samples[i++ & 1023];
    t += 0.004;
    monitor.AddShaftBodyToTracker(t, std::get<TransformMessage>(s[0]).transform,
                                  TransformStatus::kOk);
    monitor.AddEmBodyToTracker(t, std::get<TransformMessage>(s[1]).transform, TransformStatus::kOk);
    const Rigid3& tip = std::get<TransformMessage>(s[4]).transform;
    monitor.Evaluate(t, std::get<TransformMessage>(s[3]).transform, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareDistrustMonitorPerSampleBaseline);

void BM_PipelinePerTrackingSample(benchmark::State& state) {
  testing::OnlineRig rig;
  NullScene scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  auto samples = Samples(rig, 1024);
  double t = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    auto& s = samples[i++ & 1023];
    t += 0.004;
    for (Message& m : s) {
      std::get<TransformMessage>(m).timestamp_s = t;
      pipeline.OnMessage(m, t);
    }
    pipeline.Tick(t);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PipelinePerTrackingSample);

// Feeds `pipeline` one tracking sample after another, the messages re-stamped.
class SampleFeed {
 public:
  SampleFeed(const testing::OnlineRig& rig, OnlinePipeline* pipeline)
      : samples_(Samples(rig, 1024)), pipeline_(pipeline) {}
  void Next() {
    auto& s = samples_[i_++ & 1023];
    t_ += 0.004;
    for (Message& m : s) {
      std::get<TransformMessage>(m).timestamp_s = t_;
      pipeline_->OnMessage(m, t_);
    }
    pipeline_->Tick(t_);
  }

 private:
  std::vector<std::vector<Message>> samples_;
  OnlinePipeline* pipeline_;
  std::size_t i_ = 0;
  double t_ = 0.0;
};

// A host's UI on its own thread: it dispatches the model's changes at 60 Hz to observers that
// copy what a widget would (every node's value, every state update for the plot).
class UiReader {
 public:
  explicit UiReader(SceneModel* model) : model_(model) {
    model_->Observe("", [this](const SceneNode& node) { nodes_ += node.updates > 0; });
    model_->ObserveHistory(
        [this](const std::vector<DistrustSample>& samples) { plotted_ += samples.size(); });
    thread_ = std::thread([this] {
      while (!stop_) {
        model_->DispatchChanges();
        std::this_thread::sleep_for(std::chrono::microseconds(16667));
      }
      model_->DispatchChanges();
    });
  }
  ~UiReader() { Stop(); }
  void Stop() {
    if (!thread_.joinable()) return;
    stop_ = true;
    thread_.join();
  }
  std::size_t plotted() const { return plotted_; }

 private:
  SceneModel* model_;
  std::atomic<bool> stop_{false};
  std::size_t nodes_ = 0;
  std::size_t plotted_ = 0;
  std::thread thread_;
};

void BM_PipelinePerTrackingSampleWithUi(benchmark::State& state) {
  testing::OnlineRig rig;
  NullScene nothing;
  OnlinePipeline bare(rig.settings, &nothing);
  SampleFeed bareFeed(rig, &bare);
  const double bare_s = benchmarks::SecondsPerCall([&] { bareFeed.Next(); }, 0.5);
  SceneModel model;
  const std::unique_ptr<SceneSink> writer = model.NewWriter();
  OnlinePipeline pipeline(rig.settings, writer.get());
  SampleFeed feed(rig, &pipeline);
  UiReader ui(&model);
  const double withUi_s = benchmarks::SecondsPerIteration(state, [&] { feed.Next(); });
  ui.Stop();
  state.SetItemsProcessed(state.iterations());
  state.counters["ratio_to_without_ui"] = withUi_s / bare_s;
  state.counters["without_ui_ns"] = bare_s * 1e9;
  state.counters["with_ui_ns"] = withUi_s * 1e9;
  // Every state update reached the plot's observer: none dropped.
  state.counters["states_not_plotted"] =
      double(model.Node(scene::kStatus)->updates) - double(ui.plotted());
}
BENCHMARK(BM_PipelinePerTrackingSampleWithUi)->UseRealTime();

void BM_FrameCopyBaseline(benchmark::State& state) {
  testing::OnlineRig rig;
  const ImageMessage frame = rig.VideoFrame(0.0, int(state.range(0)), int(state.range(1)));
  std::vector<std::uint8_t> copy(frame.pixels.size());
  for (auto _ : state) {
    std::memcpy(copy.data(), frame.pixels.data(), copy.size());
    benchmark::DoNotOptimize(copy.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrameCopyBaseline)->Args({720, 576})->Args({1920, 1080});

void BM_PipelinePerVideoFrameWithOverlay(benchmark::State& state) {
  testing::OnlineRig rig;
  NullScene scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  for (const auto& s : Samples(rig, 50)) {
    for (const Message& m : s) pipeline.OnMessage(m, 0.196);
  }
  pipeline.OnMessage(rig.BScan(0.196, 400, 300), 0.196);
  const ImageMessage frame = rig.VideoFrame(0.196, int(state.range(0)), int(state.range(1)));
  for (auto _ : state) pipeline.OnMessage(frame, 0.196);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PipelinePerVideoFrameWithOverlay)->Args({720, 576})->Args({1920, 1080});

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
