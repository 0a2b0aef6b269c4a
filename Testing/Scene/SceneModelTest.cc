// The scene model fed by the real online pipeline: the node tree, its composition, update
// counts, coalesced notifications, the distrust history and the images' hand-over.
#include <gtest/gtest.h>

#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "Support/AllocationCounter.h"
#include "Support/PoseMatchers.h"

namespace emtrust {
namespace {

using testing::OnlineRig;
using testing::PosesNear;

constexpr double kSample_s = 0.004;

// What a host does with a pipeline: the received transforms into the model, the messages into
// the pipeline, the pipeline's results through a writer.
struct HostRun {
  explicit HostRun(OnlineRig& rig) : rig(rig), writer(model.NewWriter()) {
    model.SetCalibration(rig.settings);
    pipeline = std::make_unique<OnlinePipeline>(rig.settings, writer.get());
  }
  void Feed(double from_s, int samples) {
    for (int i = 0; i < samples; ++i) {
      const double t = from_s + i * kSample_s;
      for (const Message& m : rig.TrackingSample(t)) {
        const auto& transform = std::get<TransformMessage>(m);
        model.SetUpstreamTransform(transform.deviceName, transform.transform, t);
        pipeline->OnMessage(m, t);
      }
      pipeline->Tick(t);
    }
  }
  OnlineRig& rig;
  SceneModel model;
  std::unique_ptr<SceneSink> writer;
  std::unique_ptr<OnlinePipeline> pipeline;
};

std::string ParentOf(const SceneModel& model, const std::string& name) {
  const std::optional<SceneNode> node = model.Node(name);
  return node ? node->parent : "(no node " + name + ")";
}

TEST(SceneModel, EveryNodeHangsUnderTheNodeOfItsFrame) {
  OnlineRig rig;
  HostRun run(rig);
  run.Feed(0.0, 25);
  run.pipeline->OnMessage(rig.BScan(24 * kSample_s), 24 * kSample_s);
  run.pipeline->OnMessage(rig.VideoFrame(24 * kSample_s), 24 * kSample_s);
  const SceneModel& model = run.model;
  EXPECT_EQ(model.NodeNames().front(), "Tracker");
  EXPECT_EQ(model.Node("Tracker")->kind, NodeKind::kFrame);
  for (const char* output :
       {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker",
        "ShaftBodyToTracker", "EmBodyToTracker", "LapBodyToTracker"}) {
    EXPECT_EQ(ParentOf(model, output), "Tracker") << output;
  }
  EXPECT_EQ(ParentOf(model, "ShaftToShaftBody"), "ShaftBodyToTracker");
  EXPECT_EQ(ParentOf(model, "EmTrackerToEmBody"), "EmBodyToTracker");
  EXPECT_EQ(ParentOf(model, "CameraToLapBody"), "LapBodyToTracker");
  EXPECT_EQ(ParentOf(model, "ShaftToEmTracker"), "EmTrackerToEmBody");
  EXPECT_EQ(ParentOf(model, "TipToEmTracker"), "EmTrackerToEmBody");
  EXPECT_EQ(ParentOf(model, "Ultrasound"), "ImageToTracker");
  EXPECT_EQ(ParentOf(model, "Overlay"), "");
  EXPECT_EQ(model.Node("Ultrasound")->kind, NodeKind::kImage);
  EXPECT_EQ(model.Node("Distrust")->kind, NodeKind::kScalar);
  EXPECT_EQ(model.Node("EMTrustStatus")->kind, NodeKind::kStatus);
  EXPECT_EQ(model.Node("ShaftToEmTracker")->origin, NodeOrigin::kUpstream);
  EXPECT_EQ(model.Node("EmTrackerToEmBody")->origin, NodeOrigin::kCalibration);
  EXPECT_EQ(model.Node("ShaftToTracker")->origin, NodeOrigin::kOutput);
}

TEST(SceneModel, ComposingUpTheTreeGivesThePosesThePipelinePublishes) {
  OnlineRig rig;
  HostRun run(rig);
  run.Feed(0.0, 25);
  const SceneModel& model = run.model;
  // Shaft → EmTracker → EmBody → Tracker through the received and calibrated nodes is the
  // pipeline's EM chain ShaftToTracker (noise-free, the transmitter still).
  EXPECT_TRUE(PosesNear(*model.NodeToTracker("ShaftToEmTracker"),
                        model.Node("ShaftToTracker")->toParent, 1e-9, 1e-12));
  EXPECT_TRUE(PosesNear(*model.NodeToTracker("ShaftToShaftBody"),
                        model.Node("ShaftToTracker")->toParent, 1e-9, 1e-12));
  EXPECT_TRUE(PosesNear(*model.NodeToTracker("TipToTracker"), rig.TrueTipToTracker(24 * kSample_s),
                        1e-6, 1e-9));
  EXPECT_FALSE(model.NodeToTracker("TipVisionToTracker"));  // no value: no pose
  EXPECT_TRUE(PosesNear(*model.NodeToTracker("Tracker"), Rigid3::Identity(), 0.0, 0.0));
}

TEST(SceneModel, AFrameReceivedBeforeItsTransformWaitsOnAFrameNodeThenMovesUnderIt) {
  SceneModel model;
  model.SetUpstreamTransform("ShaftToEmTracker", Rigid3::Identity(), 1.0);
  EXPECT_EQ(ParentOf(model, "ShaftToEmTracker"), "EmTracker");
  EXPECT_EQ(model.Node("EmTracker")->kind, NodeKind::kFrame);
  EXPECT_FALSE(model.NodeToTracker("ShaftToEmTracker"));
  model.SetUpstreamTransform("EmTrackerToTracker", Rigid3::Identity(), 1.0);
  EXPECT_EQ(ParentOf(model, "ShaftToEmTracker"), "EmTrackerToTracker");
  EXPECT_TRUE(model.NodeToTracker("ShaftToEmTracker"));
  // A transform out of the root frame does not take the root's children.
  model.SetUpstreamTransform("TrackerToReference", Rigid3::Identity(), 1.0);
  EXPECT_EQ(ParentOf(model, "EmTrackerToTracker"), "Tracker");
}

TEST(SceneModel, UpdatesAreCountedAndEachChangedNodeIsNotifiedOncePerDispatch) {
  OnlineRig rig;
  HostRun run(rig);
  std::map<std::string, int> notified;
  int shaftCalls = 0;
  double shaftTime_s = 0.0;
  run.model.Observe("", [&](const SceneNode& node) { ++notified[node.name]; });
  run.model.Observe("ShaftToTracker", [&](const SceneNode& node) {
    ++shaftCalls;
    shaftTime_s = node.time_s;
  });
  run.Feed(0.0, 50);
  EXPECT_EQ(shaftCalls, 0);  // nothing before the host dispatches
  run.model.DispatchChanges();
  EXPECT_EQ(shaftCalls, 1);
  EXPECT_DOUBLE_EQ(shaftTime_s, 49 * kSample_s);
  EXPECT_EQ(run.model.Node("ShaftToTracker")->updates, 50u);
  EXPECT_EQ(run.model.Node("ShaftBodyToTracker")->updates, 50u);
  for (const auto& [name, calls] : notified) EXPECT_EQ(calls, 1) << name;
  EXPECT_EQ(notified.count("ShaftToTracker"), 1u);
  EXPECT_EQ(notified.count("EMTrustStatus"), 1u);
  run.model.DispatchChanges();  // nothing changed since
  EXPECT_EQ(shaftCalls, 1);
  run.Feed(50 * kSample_s, 1);
  run.model.DispatchChanges();
  EXPECT_EQ(shaftCalls, 2);
}

TEST(SceneModel, TheWakeComesOnceAtTheFirstChangeAfterADispatch) {
  SceneModel model;
  int wakes = 0;
  model.SetWake([&] { ++wakes; });
  const auto writer = model.NewWriter();
  for (int i = 0; i < 10; ++i) writer->SetTransform("ShaftToTracker", Rigid3::Identity(), i);
  EXPECT_EQ(wakes, 1);
  model.DispatchChanges();
  writer->SetScalar("Distrust", 1.0, 11);
  writer->SetState(TrustState::kOk, "", 11);
  EXPECT_EQ(wakes, 2);
}

TEST(SceneModel, TheHistoryKeepsEveryUpdateWithItsOwnThreadsValues) {
  SceneModel model;
  std::vector<DistrustSample> seen;
  model.ObserveHistory([&](const std::vector<DistrustSample>& samples) {
    seen.insert(seen.end(), samples.begin(), samples.end());
  });
  const auto tracking = model.NewWriter();
  const auto images = model.NewWriter();
  for (int i = 0; i < 100; ++i) {
    tracking->SetScalar("Distrust", i, i);
    tracking->SetScalar("DistrustTranslation_mm", 0.5 * i, i);
    if (i == 50) images->SetState(TrustState::kCorrected, "", i);  // between the scalars and state
    tracking->SetScalar("TipError_mm", 2.0 * i, i);
    tracking->SetState(i % 2 ? TrustState::kDistorted : TrustState::kOk, "", i);
  }
  model.DispatchChanges();
  ASSERT_EQ(seen.size(), 101u);
  EXPECT_EQ(seen[50].state, TrustState::kCorrected);
  EXPECT_TRUE(std::isnan(seen[50].distrust));
  for (int i = 0; i < 100; ++i) {
    const DistrustSample& s = seen[i < 50 ? i : i + 1];
    EXPECT_DOUBLE_EQ(s.distrust, i);
    EXPECT_DOUBLE_EQ(s.translation_mm, 0.5 * i);
    EXPECT_DOUBLE_EQ(s.tipError_mm, 2.0 * i);
    EXPECT_TRUE(std::isnan(s.rotation_deg));  // not given: not known
    EXPECT_EQ(s.state, i % 2 ? TrustState::kDistorted : TrustState::kOk);
  }
  EXPECT_EQ(model.Node("TipError_mm")->origin, NodeOrigin::kTruth);
}

TEST(SceneModel, ADistortedSampleJustAfterAVisionCorrectionIsShownCorrected) {
  SceneModel model;
  const auto tracking = model.NewWriter();
  const auto images = model.NewWriter();
  images->SetState(TrustState::kCorrected, "", 10.0);
  tracking->SetScalar("Distrust", 9.0, 10.1);
  tracking->SetState(TrustState::kDistorted, "", 10.1);
  EXPECT_EQ(model.Node("EMTrustStatus")->state, TrustState::kCorrected);
  tracking->SetState(TrustState::kOk, "", 10.15);  // an OK sample is OK whatever came before
  EXPECT_EQ(model.Node("EMTrustStatus")->state, TrustState::kOk);
  tracking->SetState(TrustState::kDistorted, "", 10.2);
  EXPECT_EQ(model.Node("EMTrustStatus")->state, TrustState::kCorrected);
  tracking->SetState(TrustState::kDistorted, "", 10.21);  // beyond the hold
  EXPECT_EQ(model.Node("EMTrustStatus")->state, TrustState::kDistorted);
  std::uint64_t cursor = 0;
  std::vector<DistrustSample> history;
  model.ReadHistory(&cursor, &history);
  ASSERT_EQ(history.size(), 5u);
  EXPECT_EQ(history[1].state, TrustState::kCorrected);
  EXPECT_DOUBLE_EQ(history[1].distrust, 9.0);  // the sample's own values
  EXPECT_EQ(history[4].state, TrustState::kDistorted);
}

TEST(SceneModel, AHistoryReaderThatFallsBehindTheRingIsToldHowManyItLost) {
  DistrustHistory history(8);
  for (int i = 0; i < 20; ++i) history.Append({double(i), TrustState::kOk});
  std::uint64_t cursor = 0;
  std::vector<DistrustSample> out;
  EXPECT_EQ(history.ReadSince(&cursor, &out), 12u);
  ASSERT_EQ(out.size(), 8u);
  EXPECT_DOUBLE_EQ(out.front().time_s, 12.0);
  EXPECT_DOUBLE_EQ(out.back().time_s, 19.0);
  out.clear();
  history.Append({20.0, TrustState::kOk});
  EXPECT_EQ(history.ReadSince(&cursor, &out), 0u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out.front().time_s, 20.0);
}

TEST(SceneModel, TheStatusTextIsTheEMTrustStatusThatRunSends) {
  SceneModel model;
  const auto writer = model.NewWriter();
  writer->SetScalar("Distrust", 7.5, 3.0);
  writer->SetScalar("DistrustTranslation_mm", 4.5, 3.0);
  writer->SetScalar("DistrustRotation_deg", 1.0, 3.0);
  writer->SetState(TrustState::kDistorted, "", 3.0);
  const SceneNode status = *model.Node("EMTrustStatus");
  EXPECT_EQ(status.state, TrustState::kDistorted);
  EXPECT_EQ(status.text, TrustStatusJson(3.0, TrustState::kDistorted, {7.5, 4.5, 1.0}, ""));
  writer->SetState(TrustState::kUnknown, "ShaftToEmTracker not received yet", 4.0);
  const SceneNode unknown = *model.Node("EMTrustStatus");
  EXPECT_EQ(unknown.reason, "ShaftToEmTracker not received yet");
  EXPECT_NE(unknown.text.find("\"Distrust\": null"), std::string::npos) << unknown.text;
  EXPECT_EQ(unknown.updates, 2u);
}

SceneImage Gray(const std::vector<std::uint8_t>& pixels, int width, double time_s) {
  SceneImage image;
  image.time_s = time_s;
  image.width = width;
  image.height = static_cast<int>(pixels.size()) / width;
  image.pixels = pixels.data();
  return image;
}

TEST(SceneModel, AnImageAReaderHoldsIsNeverWrittenOver) {
  SceneModel model;
  const auto writer = model.NewWriter();
  std::vector<std::uint8_t> pixels(12, 1);
  writer->SetImage("Ultrasound", Gray(pixels, 4, 1.0));
  const std::shared_ptr<const NodeImage> held = model.Node("Ultrasound")->image;
  for (std::uint8_t value = 2; value < 10; ++value) {
    pixels.assign(12, value);
    writer->SetImage("Ultrasound", Gray(pixels, 4, value));
  }
  EXPECT_EQ(held->pixels, std::vector<std::uint8_t>(12, 1));
  EXPECT_DOUBLE_EQ(held->time_s, 1.0);
  const SceneNode latest = *model.Node("Ultrasound");
  EXPECT_EQ(latest.image->pixels, std::vector<std::uint8_t>(12, 9));
  EXPECT_EQ(latest.updates, 9u);
  EXPECT_TRUE(latest.image->placed);
  // Its frame waits on a frame node until the transform that places it comes.
  EXPECT_EQ(latest.parent, "Image");
  writer->SetTransform("ImageToTracker", Rigid3::Identity(), 10.0);
  EXPECT_EQ(model.Node("Ultrasound")->parent, "ImageToTracker");
}

TEST(SceneModel, WritesAllocateNothingOnceEachNodeHasItsFirstValue) {
  OnlineRig rig;
  HostRun run(rig);
  std::vector<std::vector<Message>> samples;
  for (int i = 0; i < 300; ++i) samples.push_back(rig.TrackingSample(i * kSample_s));
  std::vector<Message> images;  // made beforehand: a copy would allocate
  for (int i = 0; i < 300; i += 10) {
    images.push_back(rig.BScan(i * kSample_s));
    images.push_back(rig.VideoFrame(i * kSample_s));
  }
  const auto feed = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      const double t = i * kSample_s;
      for (const Message& m : samples[i]) {
        const auto& transform = std::get<TransformMessage>(m);
        run.model.SetUpstreamTransform(transform.deviceName, transform.transform, t);
        run.pipeline->OnMessage(m, t);
      }
      if (i % 10 == 0) {
        run.pipeline->OnMessage(images[i / 5], t);
        run.pipeline->OnMessage(images[i / 5 + 1], t);
      }
      run.pipeline->Tick(t);
    }
  };
  feed(0, 100);
  run.model.DispatchChanges();
  const std::size_t before = testing::AllocationCount();
  feed(100, 300);
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  EXPECT_EQ(run.model.Node("ShaftToTracker")->updates, 300u);
}

}  // namespace
}  // namespace emtrust
