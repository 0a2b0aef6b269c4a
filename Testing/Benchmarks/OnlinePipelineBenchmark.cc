// Online pipeline cost in-process: per tracking sample (five transforms: two optical bodies,
// the laparoscope, two EM sensors) against the bare DistrustMonitor per sample, and per video
// frame with the overlay drawn (720×576 PAL and 1920×1080) against a memcpy of the frame.
// Goal for the tracking path: ≥ 100 000 samples/s on one core.
#include <benchmark/benchmark.h>

#include <cstring>

#include "Pipeline/OnlineRig.h"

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
