// OpenIGTLinkIF's nodes as the pipeline's input: transform and volume nodes made and modified as
// OpenIGTLinkIF makes them from a PlusServer's messages, in Slicer's real MRML scene, observed by
// MrmlNodeInput; the pipeline fed so gives what it gives fed directly, and a whole session runs on
// them with its results written back into the same scene.
#include <gtest/gtest.h>
#include <vtkCollection.h>
#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cstring>
#include <map>
#include <thread>

#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "MRML/MrmlNodeInput.h"
#include "MRML/MrmlSceneWriter.h"
#include "OpenIgtLinkIfNodes.h"
#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"

namespace emtrust {
namespace {

using testing::OnlineRig;
using testing::SceneRecord;
constexpr double kSample_s = 0.004;

MrmlNodeInput::Names RigNames() {
  return {{"ShaftBodyToTracker", "EmBodyToTracker", "LapBodyToTracker", "ShaftToEmTracker",
           "TipToEmTracker"},
          {"Image_Image", "Video_Video"}};
}

// Distrust after every sample of a run that turns distorted halfway.
template <class Feed>
std::vector<double> DistrustOf(OnlineRig& rig, Feed feed) {
  SceneRecord record;
  OnlinePipeline pipeline(rig.settings, &record);
  std::vector<double> distrust;
  for (int i = 0; i < 200; ++i) {
    const double t = i * kSample_s;
    rig.emError = i < 100 ? Rigid3::Identity() : Rigid3(Eigen::Translation3d(0, 4.0, 1.0));
    for (const Message& m : rig.TrackingSample(t)) feed(m, t, pipeline);
    pipeline.Tick(t);
    const auto found = record.scalars.find("Distrust");
    distrust.push_back(found == record.scalars.end() ? -1.0 : found->second);
  }
  return distrust;
}

TEST(MrmlNodeInput, TransformNodesMadeAsOpenIgtLinkIfMakesThemGiveTheDirectDistrust) {
  OnlineRig direct;
  const std::vector<double> expected =
      DistrustOf(direct, [](const Message& m, double t, OnlinePipeline& p) { p.OnMessage(m, t); });

  OnlineRig viaNodes;
  vtkNew<vtkMRMLScene> scene;
  testing::OpenIgtLinkIfNodes igtlif(scene);
  OnlinePipeline* target = nullptr;
  double now_s = 0.0;
  MrmlNodeInput input(
      scene, RigNames(), [&](Message m) { target->OnMessage(m, now_s); }, [&] { return now_s; });
  const std::vector<double> fed =
      DistrustOf(viaNodes, [&](const Message& m, double t, OnlinePipeline& p) {
        target = &p;
        now_s = t;
        igtlif.Receive(m);
      });
  ASSERT_EQ(fed.size(), expected.size());
  for (std::size_t i = 0; i < fed.size(); ++i) EXPECT_NEAR(fed[i], expected[i], 1e-9) << i;
  EXPECT_GT(expected.back(), expected.front() + 1.0) << "the second half is distorted";
  EXPECT_EQ(input.skipped(), 0u);
  EXPECT_EQ(input.forwarded(), 200u * direct.TrackingSample(0).size());
}

TEST(MrmlNodeInput, VolumeNodesGiveTheImageTheyCameAs) {
  OnlineRig rig;
  vtkNew<vtkMRMLScene> scene;
  testing::OpenIgtLinkIfNodes igtlif(scene);
  std::vector<ImageMessage> received;
  MrmlNodeInput input(
      scene, RigNames(), [&](Message m) { received.push_back(std::get<ImageMessage>(m)); },
      [] { return 12.5; });
  ImageMessage bscan = rig.BScan(0.0, 64, 48);
  bscan.deviceName = "Image_Image";
  bscan.spacing_mm = Eigen::Vector3d(0.2, 0.25, 1.0);
  for (std::size_t k = 0; k < bscan.pixels.size(); ++k) bscan.pixels[k] = std::uint8_t(k * 7);
  igtlif.Receive(bscan);
  ImageMessage video = rig.VideoFrame(0.0, 32, 24);
  video.deviceName = "Video_Video";
  igtlif.Receive(video);
  ASSERT_EQ(received.size(), 2u);
  const ImageMessage& back = received[0];
  EXPECT_EQ(back.deviceName, "Image_Image");
  EXPECT_EQ(back.timestamp_s, 12.5);
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.pixels, bscan.pixels);
  EXPECT_LT((back.spacing_mm - bscan.spacing_mm).norm(), 1e-12);
  EXPECT_LT(
      (back.imageToReference.matrix() - bscan.imageToReference.matrix()).cwiseAbs().maxCoeff(),
      1e-9);
  EXPECT_EQ(received[1].format, PixelFormat::kRgb8);
  EXPECT_EQ(received[1].pixels, video.pixels);
}

// Where the nodes' producer keeps each message's own time stamp (OpenIGTLinkIF, on the
// connector's device of the node), the message carries it; where it has none, the arrival stamp.
TEST(MrmlNodeInput, MessagesCarryTheSendersTimeStampWhereTheProducerKeepsIt) {
  OnlineRig rig;
  vtkNew<vtkMRMLScene> scene;
  testing::OpenIgtLinkIfNodes igtlif(scene);
  std::map<std::string, double> sent_s;  // by node name, as a connector keeps it by device
  std::vector<TransformMessage> received;
  MrmlNodeInput input(
      scene, RigNames(), [&](Message m) { received.push_back(std::get<TransformMessage>(m)); },
      [] { return 1000.0; },
      [&](vtkMRMLNode* node) -> std::optional<double> {
        const auto found = sent_s.find(node->GetName());
        if (found == sent_s.end()) return std::nullopt;
        return found->second;
      });
  const std::vector<Message> sample = rig.TrackingSample(0.25);
  for (const Message& m : sample) {
    const auto& transform = std::get<TransformMessage>(m);
    if (transform.deviceName != "ShaftBodyToTracker") sent_s[transform.deviceName] = 17.125;
    igtlif.Receive(m);
  }
  ASSERT_EQ(received.size(), sample.size());
  for (const TransformMessage& m : received) {
    EXPECT_EQ(m.timestamp_s, m.deviceName == "ShaftBodyToTracker" ? 1000.0 : 17.125)
        << m.deviceName;
  }
  EXPECT_EQ(input.messageStamped(), sample.size() - 1);
  EXPECT_EQ(input.forwarded(), sample.size());
}

TEST(MrmlNodeInput, ANonRigidMatrixIsSkippedNamingTheNode) {
  vtkNew<vtkMRMLScene> scene;
  testing::OpenIgtLinkIfNodes igtlif(scene);
  std::uint64_t sunk = 0;
  MrmlNodeInput input(
      scene, RigNames(), [&](Message) { ++sunk; }, [] { return 0.0; });
  TransformMessage sheared;
  sheared.deviceName = "ShaftToEmTracker";
  igtlif.Receive(sheared);
  auto* node =
      vtkMRMLLinearTransformNode::SafeDownCast(scene->GetFirstNodeByName("ShaftToEmTracker"));
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix(0, 1) = 0.5;
  node->SetMatrixTransformToParent(testing::ToVtk(matrix));
  EXPECT_EQ(sunk, 1u);
  EXPECT_EQ(input.skipped(), 1u);
  EXPECT_NE(input.lastError().find("ShaftToEmTracker"), std::string::npos) << input.lastError();
  // A node of another name is none of the input's business.
  TransformMessage other;
  other.deviceName = "StylusToTracker";
  igtlif.Receive(other);
  EXPECT_EQ(sunk, 1u);
}

// The module's loop without Slicer's application: OpenIGTLinkIF's nodes in, the session on its
// threads, its results written back into the same scene on this (the scene's) thread.
TEST(MrmlNodeInput, ASessionRunsOnTheNodesAndWritesItsResultsIntoTheSameScene) {
  OnlineRig rig;
  vtkNew<vtkMRMLScene> scene;
  testing::OpenIgtLinkIfNodes igtlif(scene);
  SceneModel model;
  PlusConfiguration calibration = testing::RigCalibrationFile(rig);
  OnlineSession session(calibration, &model);
  UpstreamSpec pushed;
  pushed.kind = UpstreamSpec::Kind::kPushed;
  session.Connect(pushed);
  const HostClock clock;
  MrmlNodeInput input(
      scene, RigNames(), [&](Message m) { session.PushUpstream(std::move(m)); },
      [&] { return clock.Now(); });
  MrmlSceneWriter writer(&model, scene);
  const double start_s = clock.Now();
  for (int i = 0; i < 150; ++i) {
    for (const Message& m : rig.TrackingSample(clock.Now() - start_s)) igtlif.Receive(m);
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
    model.DispatchChanges();
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (session.status().evaluatedSamples < 100 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  model.DispatchChanges();
  EXPECT_GE(session.status().evaluatedSamples, 100u);
  ASSERT_TRUE(writer.NodeFor("TipToTracker"));
  EXPECT_STREQ(writer.NodeFor("TipToTracker")->GetAttribute("EMTrust.State"), "OK");
  EXPECT_EQ(scene->GetNodesByName("ShaftBodyToTracker")->GetNumberOfItems(), 1)
      << "the received node is OpenIGTLinkIF's, not a second one";
}

}  // namespace
}  // namespace emtrust
