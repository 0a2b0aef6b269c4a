// The module's models in Slicer's real MRML scene: the fused tip's model is shown only while the
// fused tip is the measured tip's own sample's, so a sample whose fused tip was left out (it did
// not fit the model, or its σ was beyond the limit) shows none, not the one before.
#include <gtest/gtest.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkNew.h>

#include <memory>

#include "MRML/MrmlModels.h"
#include "Pipeline/OnlinePipeline.h"
#include "Pipeline/SceneSink.h"
#include "Scene/SceneModel.h"

namespace emtrust {
namespace {

bool FusedTipShown(vtkMRMLScene* scene) {
  auto* model =
      vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode("EMTrustFusedTip", "vtkMRMLModelNode"));
  return model && model->GetModelDisplayNode() && model->GetModelDisplayNode()->GetVisibility();
}

TEST(MrmlModels, TheFusedTipIsShownOnlyWithItsOwnSamplesMeasuredTip) {
  SceneModel model;
  std::unique_ptr<SceneSink> writer = model.NewWriter();
  vtkNew<vtkMRMLScene> scene;
  CreateTransducerAndFrameModels(scene, &model);
  auto* fused =
      vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode("EMTrustFusedTip", "vtkMRMLModelNode"));
  ASSERT_TRUE(fused && fused->GetParentTransformNode());
  EXPECT_STREQ(fused->GetParentTransformNode()->GetName(), outputs::kTipFusedToTracker);
  EXPECT_FALSE(FusedTipShown(scene)) << "nothing fused yet";

  const Rigid3 pose = Rigid3::Identity();
  writer->SetTransform(outputs::kTipToTracker, pose, 1.0);
  writer->SetTransform(outputs::kTipFusedToTracker, pose, 1.0);
  writer->SetState(TrustState::kCorrected, "", 1.0);
  model.DispatchChanges();
  UpdateModelColours(scene, model);
  EXPECT_TRUE(FusedTipShown(scene));

  // The next sample's fused tip cannot be trusted: it is not published.
  writer->SetTransform(outputs::kTipToTracker, pose, 1.025);
  writer->SetState(TrustState::kDistorted, "the fused tip is uncertain", 1.025);
  model.DispatchChanges();
  UpdateModelColours(scene, model);
  EXPECT_FALSE(FusedTipShown(scene)) << "not the sample before's fused tip";
}

}  // namespace
}  // namespace emtrust
