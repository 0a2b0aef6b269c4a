// The scene model written into Slicer's real MRML scene (Slicer v5.2.2's MRML core): the real
// online pipeline feeds the model, the host's dispatch writes the nodes; then the scene is saved
// as .mrml (volumes as NRRD, the status as text) and read back.
#include <gtest/gtest.h>
#include <itkFactoryRegistration.h>
#include <unistd.h>
#include <vtkCallbackCommand.h>
#include <vtkCollection.h>
#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLStorageNode.h>
#include <vtkMRMLTextNode.h>
#include <vtkMRMLVectorVolumeNode.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "MRML/MrmlSceneWriter.h"
#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "Scene/SlicerNodes.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::OnlineRig;
constexpr double kSample_s = 0.004;

Eigen::Matrix4d FromVtk(vtkMatrix4x4* vtk) {
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix(r, c) = vtk->GetElement(r, c);
  }
  return matrix;
}

Eigen::Matrix4d ToWorld(vtkMRMLTransformableNode* node) {
  vtkNew<vtkMatrix4x4> toWorld;  // identity without a parent
  if (vtkMRMLTransformNode* parent = node->GetParentTransformNode()) {
    parent->GetMatrixTransformToWorld(toWorld);
  }
  return FromVtk(toWorld);
}

Eigen::Matrix4d IjkToRas(vtkMRMLVolumeNode* volume) {
  vtkNew<vtkMatrix4x4> ijkToRas;
  volume->GetIJKToRASMatrix(ijkToRas);
  return FromVtk(ijkToRas);
}

// Counts the nodes added to a scene, by name.
class AddedNodes {
 public:
  explicit AddedNodes(vtkMRMLScene* scene) {
    callback_->SetClientData(this);
    callback_->SetCallback([](vtkObject*, unsigned long, void* self, void* node) {
      auto* added = static_cast<vtkMRMLNode*>(node);
      if (added && added->GetName()) ++static_cast<AddedNodes*>(self)->count[added->GetName()];
    });
    scene->AddObserver(vtkMRMLScene::NodeAddedEvent, callback_);
  }
  std::map<std::string, int> count;

 private:
  vtkNew<vtkCallbackCommand> callback_;
};

// The rig's tracking with a B-scan and a laparoscope frame every 10 samples through the
// pipeline into the model, dispatched to the scene every 5 samples as a host's timer would.
struct Session {
  Session() : writer(model.NewWriter()) {
    model.SetCalibration(rig.settings);
    pipeline = std::make_unique<OnlinePipeline>(rig.settings, writer.get());
  }
  void Run(int samples) {
    for (int i = 0; i < samples; ++i) {
      const double t = (done + i) * kSample_s;
      for (const Message& m : rig.TrackingSample(t)) {
        const auto& transform = std::get<TransformMessage>(m);
        model.SetUpstreamTransform(transform.deviceName, transform.transform, t);
        pipeline->OnMessage(m, t);
      }
      pipeline->Tick(t);
      if ((done + i) % 10 == 9) {
        pipeline->OnMessage(rig.BScan(t), t);
        pipeline->OnMessage(rig.VideoFrame(t, 160, 120), t);
      }
      if (i % 5 == 4) model.DispatchChanges();
    }
    done += samples;
    model.DispatchChanges();
  }
  OnlineRig rig;
  SceneModel model;
  std::unique_ptr<SceneSink> writer;
  std::unique_ptr<OnlinePipeline> pipeline;
  int done = 0;
};

class MrmlScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { itk::itkFactoryRegistration(); }  // ITK's image IO for NRRD
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("emtrust_mrml_" + std::to_string(getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(MrmlScene, TheContractsNodesAreCreatedOnceThenOnlyModified) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  AddedNodes added(scene);
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(200);
  for (const char* name : {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker",
                           "ShaftBodyToTracker", "EmBodyToTracker", "ShaftToEmTracker",
                           "Ultrasound", "Overlay", "EMTrustStatus"}) {
    EXPECT_EQ(added.count[name], 1) << name;
    ASSERT_TRUE(writer.NodeFor(name)) << name;
    EXPECT_EQ(scene->GetNodesByName(name)->GetNumberOfItems(), 1) << name;
  }
  EXPECT_EQ(writer.NodeFor("Distrust"), nullptr) << "scalars are attributes, not nodes";
  EXPECT_STREQ(writer.NodeFor("Ultrasound")->GetClassName(), "vtkMRMLScalarVolumeNode");
  EXPECT_STREQ(writer.NodeFor("Overlay")->GetClassName(), "vtkMRMLVectorVolumeNode");
  EXPECT_STREQ(writer.NodeFor("EMTrustStatus")->GetClassName(), "vtkMRMLTextNode");
}

// Each transform node's pose in Slicer's world is the model's pose in the tracker frame, to the
// last digit; the B-scan's voxels land where the pipeline placed its pixels, with their values.
TEST_F(MrmlScene, PosesParentsAndTheBScansGeometryAreTheModels) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(120);
  for (const std::string& name : session.model.NodeNames()) {
    auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(writer.NodeFor(name));
    if (!transform) continue;
    vtkNew<vtkMatrix4x4> toWorld;
    transform->GetMatrixTransformToWorld(toWorld);
    EXPECT_LT(
        (FromVtk(toWorld) - session.model.NodeToTracker(name)->matrix()).cwiseAbs().maxCoeff(),
        1e-9)
        << name;
  }
  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(writer.NodeFor("Ultrasound"));
  ASSERT_TRUE(bscan && bscan->GetParentTransformNode());
  EXPECT_STREQ(bscan->GetParentTransformNode()->GetName(), "ImageToTracker");
  const std::shared_ptr<const NodeImage> image = session.model.Node("Ultrasound")->image;
  const Eigen::Matrix4d voxelToTracker = ToWorld(bscan) * IjkToRas(bscan);
  int dims[3];
  bscan->GetImageData()->GetDimensions(dims);
  EXPECT_EQ(dims[0], image->width);
  EXPECT_EQ(dims[1], image->height);
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{99, 79}, std::pair{31, 17}}) {
    const Eigen::Vector3d expected =
        image->imageToTracker *
        Eigen::Vector3d(i * image->spacing_mm.x(), j * image->spacing_mm.y(), 0);
    EXPECT_LT(((voxelToTracker * Eigen::Vector4d(i, j, 0, 1)).head<3>() - expected).norm(), 1e-9);
    EXPECT_EQ(*static_cast<unsigned char*>(bscan->GetImageData()->GetScalarPointer(i, j, 0)),
              image->pixels[std::size_t(j) * image->width + i]);
  }
  auto* overlay = vtkMRMLVectorVolumeNode::SafeDownCast(writer.NodeFor("Overlay"));
  ASSERT_TRUE(overlay && overlay->GetImageData());
  EXPECT_EQ(overlay->GetImageData()->GetNumberOfScalarComponents(), 3);
  EXPECT_EQ(overlay->GetParentTransformNode(), nullptr);
}

// The B-scan's parent moves with every EM sample after its frame; its voxels stay where the
// frame was taken (they moved with the probe before, by millimetres between two frames).
TEST_F(MrmlScene, TheBScanStaysWhereItsFrameWasTakenWhileItsParentMoves) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(120);  // the last sample's frame
  const Eigen::Matrix4d imageToTracker = session.model.NodeToTracker("ImageToTracker")->matrix();
  session.Run(8);  // EM samples only, dispatched
  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(writer.NodeFor("Ultrasound"));
  ASSERT_TRUE(bscan && bscan->GetParentTransformNode());
  EXPECT_GT((session.model.NodeToTracker("ImageToTracker")->matrix() - imageToTracker)
                .cwiseAbs()
                .maxCoeff(),
            1e-6)
      << "the probe did not move";
  const std::shared_ptr<const NodeImage> image = session.model.Node("Ultrasound")->image;
  const Eigen::Matrix4d voxelToTracker = ToWorld(bscan) * IjkToRas(bscan);
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{99, 79}}) {
    const Eigen::Vector3d expected =
        image->imageToTracker *
        Eigen::Vector3d(i * image->spacing_mm.x(), j * image->spacing_mm.y(), 0);
    EXPECT_LT(((voxelToTracker * Eigen::Vector4d(i, j, 0, 1)).head<3>() - expected).norm(), 1e-9);
  }
}

TEST_F(MrmlScene, TheStateIsATextNodeAndAttributesOfTheOutputs) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(60);
  const SceneNode status = *session.model.Node("EMTrustStatus");
  auto* text = vtkMRMLTextNode::SafeDownCast(writer.NodeFor("EMTrustStatus"));
  ASSERT_TRUE(text);
  EXPECT_EQ(text->GetText(), status.text);
  vtkMRMLNode* tip = writer.NodeFor("TipToTracker");
  EXPECT_STREQ(tip->GetAttribute("EMTrust.State"), ToString(status.state));
  EXPECT_NEAR(std::stod(tip->GetAttribute("EMTrust.Distrust")),
              session.model.Node("Distrust")->value, 1e-6);
  EXPECT_STREQ(writer.NodeFor("ShaftBodyToTracker")->GetAttribute("EMTrust.Origin"), "upstream");
}

// The tracking stops: the state turns UNKNOWN while the outputs keep their last poses; each of
// them says UNKNOWN too (they said the state they were last written with, OK).
TEST_F(MrmlScene, EveryOutputCarriesTheLatestStateWhenItsPoseStaysTheSame) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(60);
  ASSERT_STRNE(writer.NodeFor("TipToTracker")->GetAttribute("EMTrust.State"), "UNKNOWN");
  session.pipeline->Tick(session.done * kSample_s + 1.0);  // a second of silence: stale
  session.model.DispatchChanges();
  ASSERT_EQ(session.model.Node("EMTrustStatus")->state, TrustState::kUnknown);
  const std::string reason = writer.NodeFor("EMTrustStatus")->GetAttribute("EMTrust.Reason");
  EXPECT_NE(reason.find("silent"), std::string::npos) << reason;
  for (const char* name :
       {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker", "Ultrasound"}) {
    vtkMRMLNode* node = writer.NodeFor(name);
    ASSERT_TRUE(node) << name;
    EXPECT_STREQ(node->GetAttribute("EMTrust.State"), "UNKNOWN") << name;
    EXPECT_EQ(node->GetAttribute("EMTrust.Reason"), reason) << name;
  }
  EXPECT_STREQ(writer.NodeFor("ShaftBodyToTracker")->GetAttribute("EMTrust.State"), nullptr)
      << "received transforms carry no state";
}

// Saved as Slicer saves a scene (.mrml, each volume and text by its storage node) and read into
// a new scene: names, parents, matrices, geometry, voxels, text and attributes are all there.
TEST_F(MrmlScene, ASavedSceneReadsBackWithAllOfIt) {
  Session session;
  vtkNew<vtkMRMLScene> scene;
  MrmlSceneWriter writer(&session.model, scene);
  session.Run(100);
  const std::string url = (folder_ / "EMTrust.mrml").string();
  // As Slicer's Save dialog does: every storable node by its default storage node (transforms
  // as ITK transform files, volumes as NRRD), the rest in the .mrml.
  for (const std::string& name : session.model.NodeNames()) {
    auto* storable = vtkMRMLStorableNode::SafeDownCast(writer.NodeFor(name));
    if (!storable) continue;
    ASSERT_TRUE(storable->AddDefaultStorageNode()) << name;
    vtkMRMLStorageNode* storage = storable->GetStorageNode();
    if (!storage) continue;  // a short text is kept in the .mrml itself
    storage->SetFileName(
        (folder_ / (name + "." + storage->GetDefaultWriteFileExtension())).string().c_str());
    ASSERT_TRUE(storage->WriteData(storable)) << name;
  }
  scene->SetURL(url.c_str());
  ASSERT_TRUE(scene->Commit());

  vtkNew<vtkMRMLScene> loaded;
  loaded->SetURL(url.c_str());
  ASSERT_TRUE(loaded->Connect());
  const auto Named = [&](const char* name) { return loaded->GetFirstNodeByName(name); };
  for (const std::string& name : session.model.NodeNames()) {
    vtkMRMLNode* original = writer.NodeFor(name);
    if (!original) continue;
    vtkMRMLNode* back = Named(name.c_str());
    ASSERT_TRUE(back) << name;
    EXPECT_STREQ(back->GetClassName(), original->GetClassName()) << name;
    EXPECT_STREQ(back->GetAttribute("EMTrust.Origin"), original->GetAttribute("EMTrust.Origin"));
    if (auto* transform = vtkMRMLTransformableNode::SafeDownCast(back)) {
      EXPECT_LT((ToWorld(transform) - ToWorld(vtkMRMLTransformableNode::SafeDownCast(original)))
                    .cwiseAbs()
                    .maxCoeff(),
                1e-9)
          << name;
    }
  }
  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(Named("Ultrasound"));
  auto* original = vtkMRMLScalarVolumeNode::SafeDownCast(writer.NodeFor("Ultrasound"));
  ASSERT_TRUE(bscan && bscan->GetImageData());
  EXPECT_LT((IjkToRas(bscan) - IjkToRas(original)).cwiseAbs().maxCoeff(), 1e-6);
  const std::size_t bytes = std::size_t(original->GetImageData()->GetNumberOfPoints());
  EXPECT_EQ(std::memcmp(bscan->GetImageData()->GetScalarPointer(),
                        original->GetImageData()->GetScalarPointer(), bytes),
            0);
  auto* overlay = vtkMRMLVectorVolumeNode::SafeDownCast(Named("Overlay"));
  ASSERT_TRUE(overlay && overlay->GetImageData());
  EXPECT_EQ(overlay->GetImageData()->GetNumberOfScalarComponents(), 3);
  auto* text = vtkMRMLTextNode::SafeDownCast(Named("EMTrustStatus"));
  ASSERT_TRUE(text);
  EXPECT_EQ(text->GetText(), session.model.Node("EMTrustStatus")->text);
  EXPECT_STREQ(Named("TipToTracker")->GetAttribute("EMTrust.State"),
               writer.NodeFor("TipToTracker")->GetAttribute("EMTrust.State"));
}

}  // namespace
}  // namespace emtrust
