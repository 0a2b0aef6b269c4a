#include "Scene/SlicerNodes.h"

#include <cmath>
#include <cstdio>

#include "Pipeline/OnlinePipeline.h"

namespace emtrust {

namespace {

std::string Number(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// A time stamp on PLUS's epoch scale (about 1.8e9 s) to the microsecond, as the status JSON has
// it: nine significant digits would keep ten seconds.
std::string Time(double time_s) {
  if (!std::isfinite(time_s)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", time_s);
  return text;
}

std::string ScalarOf(const SceneModel& model, const char* name) {
  const std::optional<SceneNode> scalar = model.Node(name);
  return scalar ? Number(scalar->value) : "";
}

// The transform node a node hangs under: its parent when that is a transform; frames (the root
// Tracker, a frame not received yet) are Slicer's world.
std::string ParentTransformOf(const SceneModel& model, const SceneNode& node) {
  if (node.parent.empty()) return "";
  const std::optional<SceneNode> parent = model.Node(node.parent);
  return parent && parent->kind == NodeKind::kTransform ? parent->name : "";
}

SlicerNodeClass ClassOf(const SceneNode& node) {
  switch (node.kind) {
    case NodeKind::kTransform:
      return SlicerNodeClass::kLinearTransform;
    case NodeKind::kImage:
      return node.image && node.image->format == PixelFormat::kRgb8
                 ? SlicerNodeClass::kVectorVolume
                 : SlicerNodeClass::kScalarVolume;
    case NodeKind::kStatus:
      return SlicerNodeClass::kText;
    case NodeKind::kFrame:
    case NodeKind::kScalar:
      break;
  }
  return SlicerNodeClass::kNone;
}

void AddState(const SceneModel& model, SlicerNodePlan* plan) {
  const std::optional<SceneNode> status = model.Node(scene::kStatus);
  auto& attributes = plan->attributes;
  const std::string prefix = kSlicerAttributePrefix;
  attributes.emplace_back(prefix + "State", status ? ToString(status->state) : "");
  attributes.emplace_back(prefix + "Reason", status ? status->reason : "");
  attributes.emplace_back(prefix + "Distrust", ScalarOf(model, outputs::kDistrust));
  attributes.emplace_back(prefix + "DistrustTranslation_mm",
                          ScalarOf(model, outputs::kDistrustTranslation));
  attributes.emplace_back(prefix + "DistrustRotation_deg",
                          ScalarOf(model, outputs::kDistrustRotation));
  attributes.emplace_back(prefix + "TipDistrust_mm", ScalarOf(model, outputs::kTipDistrust));
  attributes.emplace_back(prefix + "TipFusedSigma_mm", ScalarOf(model, outputs::kTipFusedSigma));
}

}  // namespace

Eigen::Matrix4d IjkToParent(const SceneModel& model, const NodeImage& image,
                            const std::string& parentTransform) {
  Eigen::Matrix4d ijkToImage = Eigen::Matrix4d::Identity();
  ijkToImage.diagonal().head<3>() = image.spacing_mm;
  if (!image.placed || parentTransform.empty()) return ijkToImage;
  const std::optional<Rigid3> parentToTracker = model.NodeToTracker(parentTransform);
  if (!parentToTracker) return ijkToImage;
  return (parentToTracker->inverse() * image.imageToTracker).matrix() * ijkToImage;
}

const char* ToString(SlicerNodeClass type) {
  switch (type) {
    case SlicerNodeClass::kLinearTransform:
      return "vtkMRMLLinearTransformNode";
    case SlicerNodeClass::kScalarVolume:
      return "vtkMRMLScalarVolumeNode";
    case SlicerNodeClass::kVectorVolume:
      return "vtkMRMLVectorVolumeNode";
    case SlicerNodeClass::kText:
      return "vtkMRMLTextNode";
    case SlicerNodeClass::kNone:
      break;
  }
  return "";
}

SlicerNodePlan PlanSlicerNode(const SceneModel& model, const SceneNode& node) {
  SlicerNodePlan plan;
  plan.type = ClassOf(node);
  plan.name = node.name;
  if (plan.type == SlicerNodeClass::kNone) return plan;
  plan.parentTransform = ParentTransformOf(model, node);
  plan.toParent = node.toParent.matrix();
  if (node.image) {
    plan.ijkToParent = IjkToParent(model, *node.image, plan.parentTransform);
    plan.components = node.image->format == PixelFormat::kRgb8 ? 3 : 1;
  }
  plan.text = node.text;
  const std::string prefix = kSlicerAttributePrefix;
  plan.attributes.emplace_back(prefix + "Origin", ToString(node.origin));
  plan.attributes.emplace_back(prefix + "Time_s", Time(node.time_s));
  plan.attributes.emplace_back(prefix + "Updates", std::to_string(node.updates));
  if (node.origin == NodeOrigin::kOutput) AddState(model, &plan);
  return plan;
}

}  // namespace emtrust
