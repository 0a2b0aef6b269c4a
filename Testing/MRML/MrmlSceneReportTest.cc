// The scene as JSON (MrmlSceneReport): every node by name with its class, parent transform and
// attributes, a transform's matrix, a volume's geometry; a repeated name kept apart by its ID.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLTextNode.h>
#include <vtkNew.h>

#include "MRML/MrmlSceneReport.h"
#include "OpenIgtLinkIfNodes.h"

namespace emtrust {
namespace {

TEST(MrmlSceneReport, NamesEveryNodeWithItsClassParentAttributesAndGeometry) {
  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLLinearTransformNode> parent;
  parent->SetName("ImageToTracker");
  parent->SetAttribute("EMTrust.State", "DISTORTED");
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose(0, 3) = 12.5;
  parent->SetMatrixTransformToParent(testing::ToVtk(pose));
  scene->AddNode(parent);
  vtkNew<vtkMRMLScalarVolumeNode> volume;
  volume->SetName("Ultrasound");
  vtkNew<vtkImageData> voxels;
  voxels->SetDimensions(8, 6, 1);
  voxels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  volume->SetAndObserveImageData(voxels);
  volume->SetSpacing(0.08, 0.08, 1.0);
  scene->AddNode(volume);
  volume->SetAndObserveTransformNodeID(parent->GetID());
  vtkNew<vtkMRMLTextNode> first, second;
  first->SetName("Note");
  second->SetName("Note");
  scene->AddNode(first);
  scene->AddNode(second);

  const nlohmann::json nodes = SceneNodesReport(scene);
  ASSERT_TRUE(nodes.contains("ImageToTracker"));
  EXPECT_EQ(nodes["ImageToTracker"]["Class"], "vtkMRMLLinearTransformNode");
  EXPECT_TRUE(nodes["ImageToTracker"]["Parent"].is_null());
  EXPECT_EQ(nodes["ImageToTracker"]["Attributes"]["EMTrust.State"], "DISTORTED");
  EXPECT_EQ(nodes["ImageToTracker"]["MatrixToParent"][0][3], 12.5);
  ASSERT_TRUE(nodes.contains("Ultrasound"));
  EXPECT_EQ(nodes["Ultrasound"]["Class"], "vtkMRMLScalarVolumeNode");
  EXPECT_EQ(nodes["Ultrasound"]["Parent"], "ImageToTracker");
  EXPECT_EQ(nodes["Ultrasound"]["Dimensions"], nlohmann::json({8, 6, 1}));
  EXPECT_EQ(nodes["Ultrasound"]["IJKToRAS"][1][1], 0.08);
  EXPECT_TRUE(nodes.contains("Note"));
  EXPECT_TRUE(nodes.contains(std::string("Note (") + second->GetID() + ")"));
}

}  // namespace
}  // namespace emtrust
