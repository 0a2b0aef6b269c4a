// What each scene node becomes in Slicer's scene, decided host-neutrally (Scene/SlicerNodes.h)
// on a model fed by the real online pipeline: classes, parents, matrices, the B-scan's IJK to
// its parent, attributes.
#include <gtest/gtest.h>

#include <map>

#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "Scene/SlicerNodes.h"

namespace emtrust {
namespace {

using testing::OnlineRig;

constexpr double kSample_s = 0.004;

// The rig's tracking, a B-scan and a laparoscope frame through the pipeline into a model.
struct Fed {
  explicit Fed(OnlineRig& rig) : writer(model.NewWriter()) {
    model.SetCalibration(rig.settings);
    pipeline = std::make_unique<OnlinePipeline>(rig.settings, writer.get());
    for (int i = 0; i < 25; ++i) {
      const double t = i * kSample_s;
      for (const Message& m : rig.TrackingSample(t)) {
        const auto& transform = std::get<TransformMessage>(m);
        model.SetUpstreamTransform(transform.deviceName, transform.transform, t);
        pipeline->OnMessage(m, t);
      }
      pipeline->Tick(t);
    }
    pipeline->OnMessage(rig.BScan(24 * kSample_s), 24 * kSample_s);
    pipeline->OnMessage(rig.VideoFrame(24 * kSample_s), 24 * kSample_s);
  }
  SlicerNodePlan Plan(const std::string& name) const {
    return PlanSlicerNode(model, *model.Node(name));
  }
  SceneModel model;
  std::unique_ptr<SceneSink> writer;
  std::unique_ptr<OnlinePipeline> pipeline;
};

std::map<std::string, std::string> Attributes(const SlicerNodePlan& plan) {
  return {plan.attributes.begin(), plan.attributes.end()};
}

TEST(SlicerNodes, EachNodeGetsItsMrmlClassAndFramesAndScalarsNone) {
  OnlineRig rig;
  const Fed fed(rig);
  EXPECT_EQ(fed.Plan("Tracker").type, SlicerNodeClass::kNone);
  EXPECT_EQ(fed.Plan("Distrust").type, SlicerNodeClass::kNone);
  for (const char* name : {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker",
                           "ShaftBodyToTracker", "ShaftToEmTracker"}) {
    EXPECT_EQ(fed.Plan(name).type, SlicerNodeClass::kLinearTransform) << name;
  }
  EXPECT_EQ(fed.Plan("Ultrasound").type, SlicerNodeClass::kScalarVolume);
  EXPECT_EQ(fed.Plan("Ultrasound").components, 1);
  EXPECT_EQ(fed.Plan("Overlay").type, SlicerNodeClass::kVectorVolume);
  EXPECT_EQ(fed.Plan("Overlay").components, 3);
  EXPECT_EQ(fed.Plan("EMTrustStatus").type, SlicerNodeClass::kText);
  EXPECT_STREQ(ToString(SlicerNodeClass::kVectorVolume), "vtkMRMLVectorVolumeNode");
}

// Composing the transform nodes up to the world gives each node's pose in the tracker frame, as
// the model composes it: world for the root's children, a transform node for a frame received.
TEST(SlicerNodes, ParentsAndMatricesComposeToTheModelsPoses) {
  OnlineRig rig;
  const Fed fed(rig);
  EXPECT_EQ(fed.Plan("ShaftToTracker").parentTransform, "");
  EXPECT_EQ(fed.Plan("Ultrasound").parentTransform, "ImageToTracker");
  for (const std::string& name : fed.model.NodeNames()) {
    SlicerNodePlan plan = fed.Plan(name);
    if (plan.type != SlicerNodeClass::kLinearTransform) continue;
    Eigen::Matrix4d toWorld = plan.toParent;
    while (!plan.parentTransform.empty()) {
      plan = fed.Plan(plan.parentTransform);
      toWorld = plan.toParent * toWorld;
    }
    const std::optional<Rigid3> expected = fed.model.NodeToTracker(name);
    ASSERT_TRUE(expected) << name;
    EXPECT_LT((toWorld - expected->matrix()).cwiseAbs().maxCoeff(), 1e-9) << name;
  }
}

// A voxel of the B-scan lands where the pipeline placed its pixel: (i·sx, j·sy, 0) of the image
// frame at the image's own pose; the overlay is a plain 2D frame.
TEST(SlicerNodes, TheBScanVoxelsLandWhereTheImagesPixelsAreInTheTrackerFrame) {
  OnlineRig rig;
  const Fed fed(rig);
  const SlicerNodePlan bscan = fed.Plan("Ultrasound");
  const SlicerNodePlan parent = fed.Plan(bscan.parentTransform);
  const std::shared_ptr<const NodeImage> image = fed.model.Node("Ultrasound")->image;
  ASSERT_TRUE(image && image->placed);
  for (const Eigen::Vector2d& ij :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(99, 79), Eigen::Vector2d(13, 41)}) {
    const Eigen::Vector4d voxel(ij.x(), ij.y(), 0.0, 1.0);
    const Eigen::Vector3d inTracker = (parent.toParent * bscan.ijkToParent * voxel).head<3>();
    const Eigen::Vector3d expected =
        image->imageToTracker *
        Eigen::Vector3d(ij.x() * image->spacing_mm.x(), ij.y() * image->spacing_mm.y(), 0.0);
    EXPECT_LT((inTracker - expected).norm(), 1e-9) << ij.transpose();
  }
  const SlicerNodePlan overlay = fed.Plan("Overlay");
  EXPECT_EQ(overlay.parentTransform, "");
  EXPECT_TRUE(overlay.ijkToParent.isApprox(Eigen::Matrix4d::Identity()));
}

TEST(SlicerNodes, OutputsCarryTheLatestStateAsAttributesAndEveryNodeItsOrigin) {
  OnlineRig rig;
  const Fed fed(rig);
  const auto tip = Attributes(fed.Plan("TipToTracker"));
  const SceneNode status = *fed.model.Node("EMTrustStatus");
  EXPECT_EQ(tip.at("EMTrust.Origin"), "output");
  EXPECT_EQ(tip.at("EMTrust.State"), ToString(status.state));
  EXPECT_EQ(tip.at("EMTrust.Reason"), status.reason);
  EXPECT_NEAR(std::stod(tip.at("EMTrust.Distrust")), fed.model.Node("Distrust")->value, 1e-6);
  EXPECT_FALSE(tip.at("EMTrust.DistrustTranslation_mm").empty());
  EXPECT_EQ(std::stoull(tip.at("EMTrust.Updates")), fed.model.Node("TipToTracker")->updates);
  const auto body = Attributes(fed.Plan("ShaftBodyToTracker"));
  EXPECT_EQ(body.at("EMTrust.Origin"), "upstream");
  EXPECT_EQ(body.count("EMTrust.State"), 0u);
  EXPECT_EQ(Attributes(fed.Plan("ShaftToShaftBody")).at("EMTrust.Origin"), "calibration");
  const SlicerNodePlan text = fed.Plan("EMTrustStatus");
  EXPECT_EQ(text.text, status.text);
  EXPECT_NE(text.text.find("\"State\""), std::string::npos) << text.text;
  EXPECT_EQ(tip.at("EMTrust.TipDistrust_mm"), "") << "no tip distrust without a bending model";
  EXPECT_EQ(tip.at("EMTrust.TipFusedSigma_mm"), "");
}

// With a bending calibration the outputs also carry the tip distrust and the fused tip's σ.
TEST(SlicerNodes, WithABendingModelOutputsCarryTheTipDistrustAndTheFusedSigma) {
  OnlineRig rig;
  rig.settings.tip = rig.HingeAtTheTip();
  rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  const Fed fed(rig);
  const auto tip = Attributes(fed.Plan("TipToTracker"));
  EXPECT_EQ(tip.at("EMTrust.State"), "CORRECTED");
  EXPECT_NEAR(std::stod(tip.at("EMTrust.TipDistrust_mm")), 5.0, 1e-6);
  const double sigma_mm = std::stod(tip.at("EMTrust.TipFusedSigma_mm"));
  EXPECT_GT(sigma_mm, 0.0);
  EXPECT_LE(sigma_mm, rig.settings.tip->maxFusedSigma_mm);
}

// A node's time on PLUS's epoch scale keeps its microseconds (the real Slicer's B-scan volume is
// matched to the frame the pipeline sent by it: Testing/SlicerApp).
TEST(SlicerNodes, TheTimeAttributeKeepsMicrosecondsOnTheEpochScale) {
  SceneModel model;
  const std::unique_ptr<SceneSink> writer = model.NewWriter();
  const double time_s = 1798182343.324797;
  writer->SetTransform("TipToTracker", Rigid3::Identity(), time_s);
  writer->SetState(TrustState::kOk, "", time_s);
  model.DispatchChanges();
  const auto tip = Attributes(PlanSlicerNode(model, *model.Node("TipToTracker")));
  EXPECT_EQ(tip.at("EMTrust.Time_s"), "1798182343.324797");
}

}  // namespace
}  // namespace emtrust
