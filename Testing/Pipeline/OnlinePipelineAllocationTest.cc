// The pipeline runs at the tracker's and the camera's rates for hours: once the first frames
// have sized its buffers, samples and frames (overlay included) must allocate nothing.
#include <gtest/gtest.h>

#include "Pipeline/OnlineRig.h"
#include "Support/AllocationCounter.h"

namespace emtrust {
namespace {

// Counts what arrives and keeps nothing: a sink that allocates would hide the pipeline's own.
class CountingScene : public SceneSink {
 public:
  void SetTransform(std::string_view, const Rigid3&, double) override { ++transforms; }
  void SetScalar(std::string_view, double, double) override { ++scalars; }
  void SetState(TrustState, std::string_view, double) override { ++states; }
  void SetImage(std::string_view, const SceneImage&) override { ++images; }
  int transforms = 0;
  int scalars = 0;
  int states = 0;
  int images = 0;
};

TEST(OnlinePipelineAllocation, SamplesBScansAndOverlaidFramesAllocateNothingAfterWarmUp) {
  testing::OnlineRig rig;
  CountingScene scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  std::vector<std::vector<Message>> samples;
  for (int i = 0; i < 1000; ++i) samples.push_back(rig.TrackingSample(i * 0.004));
  std::vector<Message> images;
  for (int i = 0; i < 100; ++i) {
    images.push_back(rig.BScan(i * 0.04));
    images.push_back(rig.VideoFrame(i * 0.04));
  }
  const auto run = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      for (const Message& m : samples[i]) pipeline.OnMessage(m, i * 0.004);
      if (i % 10 == 0) {
        pipeline.OnMessage(images[i / 5], i * 0.004);
        pipeline.OnMessage(images[i / 5 + 1], i * 0.004);
      }
      pipeline.Tick(i * 0.004);
    }
  };
  run(0, 100);
  const std::size_t before = testing::AllocationCount();
  run(100, 1000);
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  EXPECT_EQ(scene.states, 1000);
  EXPECT_GE(scene.images, 180);
}

}  // namespace
}  // namespace emtrust
