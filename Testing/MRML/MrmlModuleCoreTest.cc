// The Slicer module's work without Slicer's application (MrmlModuleCore): the parameter node's
// calibration and input, a session on OpenIGTLinkIF's nodes (or on its own OpenIGTLink client),
// its results in the scene at each Update(), the models under the output transforms in the
// state's colour and the B-scan's textured rectangle; refusals that name the parameter.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCollection.h>
#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "IGTL/IgtlServer.h"
#include "MRML/MrmlModels.h"
#include "MRML/MrmlModuleCore.h"
#include "MRML/MrmlParameters.h"
#include "OpenIgtLinkIfNodes.h"
#include "Pipeline/OnlineRig.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::OnlineRig;

class ModuleCore : public ::testing::Test {
 protected:
  void SetUp() override {
    calibration_ =
        fs::temp_directory_path() / ("emtrust_core_" + std::to_string(getpid()) + ".xml");
    testing::RigCalibrationFile(rig_).Save(calibration_.string());
  }
  void TearDown() override { fs::remove(calibration_); }

  void SetParameters(ModuleParameters::Input input, const std::string& upstream = "") {
    ModuleParameters parameters;
    parameters.input = input;
    parameters.calibrationPath = calibration_.string();
    if (!upstream.empty()) parameters.upstream = upstream;
    WriteParameters(parameters, core_.parameterNode());
  }

  // Updates as the panel's timer does until `done` holds, within a bound.
  template <class Done>
  bool UpdateUntil(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      core_.Update();
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  const char* StateShown() const {
    vtkMRMLNode* tip = scene_->GetFirstNode("TipToTracker", "vtkMRMLLinearTransformNode");
    return tip ? tip->GetAttribute("EMTrust.State") : nullptr;
  }

  OnlineRig rig_;
  fs::path calibration_;
  vtkNew<vtkMRMLScene> scene_;
  MrmlModuleCore core_{scene_};
};

TEST_F(ModuleCore, OnOpenIgtLinkIfsNodesItWritesTheResultsAndColoursTheModels) {
  SetParameters(ModuleParameters::Input::kNodes);
  core_.Start();
  ASSERT_TRUE(core_.running());
  testing::OpenIgtLinkIfNodes igtlif(scene_);
  const HostClock clock;
  const double start_s = clock.Now();
  for (int i = 0; i < 100; ++i) {
    for (const Message& m : rig_.TrackingSample(clock.Now() - start_s)) igtlif.Receive(m);
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
    core_.Update();
  }
  ASSERT_TRUE(UpdateUntil([&] { return StateShown() && std::string(StateShown()) == "OK"; }))
      << (StateShown() ? StateShown() : "no TipToTracker");
  core_.CreateModels();
  core_.Update();
  for (const auto& [model, parent] :
       {std::pair{"EMTrustShaft", "ShaftToTracker"}, std::pair{"EMTrustTip", "TipToTracker"},
        std::pair{"EMTrustBScanFrame", "ImageToTracker"}}) {
    auto* node = vtkMRMLModelNode::SafeDownCast(scene_->GetFirstNode(model, "vtkMRMLModelNode"));
    ASSERT_TRUE(node && node->GetPolyData()) << model;
    EXPECT_GT(node->GetPolyData()->GetNumberOfPoints(), 0) << model;
    ASSERT_TRUE(node->GetParentTransformNode()) << model;
    EXPECT_STREQ(node->GetParentTransformNode()->GetName(), parent) << model;
  }
  EXPECT_EQ(scene_->GetNodesByName("TipToTracker")->GetNumberOfItems(), 1);
  double rgb[3];
  vtkMRMLModelNode::SafeDownCast(scene_->GetFirstNode("EMTrustBScanFrame", "vtkMRMLModelNode"))
      ->GetModelDisplayNode()
      ->GetColor(rgb);
  EXPECT_LT(rgb[0], 0.5);  // OK's green
  EXPECT_GT(rgb[1], 0.5);
  core_.Stop();
  EXPECT_FALSE(core_.running());
  EXPECT_TRUE(scene_->GetFirstNode("TipToTracker")) << "the results stay in the scene";
}

// Its own OpenIGTLink client to a device server on loopback (as to a PlusServer).
TEST_F(ModuleCore, OnItsOwnClientToADeviceServer) {
  IgtlServerOptions options;
  options.port = 0;
  IgtlServer server(options);
  server.Start();
  std::atomic<bool> stop{false};
  std::thread sender([&] {
    const HostClock clock;
    const double start_s = clock.Now();
    while (!stop) {
      const double now_s = clock.Now();  // one tracker sample: one time for all its poses
      for (Message& m : rig_.TrackingSample(now_s - start_s)) {
        std::get<TransformMessage>(m).timestamp_s = now_s;
        server.Broadcast(m);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(4));
    }
  });
  SetParameters(ModuleParameters::Input::kUpstream, "127.0.0.1:" + std::to_string(server.port()));
  core_.Start();
  const bool ok = UpdateUntil([&] { return StateShown() && std::string(StateShown()) == "OK"; });
  stop = true;
  sender.join();
  EXPECT_TRUE(ok) << (StateShown() ? StateShown() : "no TipToTracker");
  EXPECT_FALSE(scene_->GetFirstNode("ShaftBodyToTracker", "vtkMRMLLinearTransformNode") == nullptr)
      << "the received transforms are in the scene too";
}

// The B-scan shown in place in 3D: a rectangle of the picture's size under ImageToTracker,
// textured with the Ultrasound volume's own voxels once that volume is there.
TEST(ModuleModels, TheBScanRectangleIsTexturedWithTheUltrasoundVolume) {
  vtkNew<vtkMRMLScene> scene;
  CreateTransducerAndFrameModels(scene, nullptr);
  auto* plane =
      vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode("EMTrustBScan", "vtkMRMLModelNode"));
  ASSERT_TRUE(plane && plane->GetPolyData());
  EXPECT_STREQ(plane->GetParentTransformNode()->GetName(), "ImageToTracker");
  vtkPolyData* rectangle = plane->GetPolyData();
  ASSERT_EQ(rectangle->GetNumberOfPoints(), 4);
  ASSERT_TRUE(rectangle->GetPointData()->GetTCoords());
  double corner[3];
  rectangle->GetPoint(2, corner);  // the far corner, texture (1, 1): half a pixel beyond the last
  EXPECT_NEAR(corner[0], 819.5 * 0.08, 1e-5);  // VTK's points are floats
  EXPECT_NEAR(corner[1], 615.5 * 0.08, 1e-5);
  UpdateBScanTexture(scene);
  EXPECT_EQ(plane->GetModelDisplayNode()->GetTextureImageDataConnection(), nullptr)
      << "no volume yet";
  vtkNew<vtkMRMLScalarVolumeNode> bscan;
  bscan->SetName("Ultrasound");
  vtkNew<vtkImageData> voxels;
  voxels->SetDimensions(820, 616, 1);
  voxels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  bscan->SetAndObserveImageData(voxels);
  scene->AddNode(bscan);
  UpdateBScanTexture(scene);
  EXPECT_EQ(plane->GetModelDisplayNode()->GetTextureImageDataConnection(),
            bscan->GetImageDataConnection());
}

TEST_F(ModuleCore, StartRefusesWhatIsMissingNamingIt) {
  WriteParameters(ModuleParameters{}, core_.parameterNode());  // no calibration path
  try {
    core_.Start();
    ADD_FAILURE() << "started without a calibration";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("CalibrationPath"), std::string::npos) << error.what();
  }
  ModuleParameters parameters;
  parameters.calibrationPath = "/nowhere/calibration.xml";
  WriteParameters(parameters, core_.parameterNode());
  try {
    core_.Start();
    ADD_FAILURE() << "started on a missing file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nowhere/calibration.xml"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(core_.running());
}

}  // namespace
}  // namespace emtrust
