#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "Scene/SceneModel.h"

namespace emtrust {

// How a scene node appears in 3D Slicer's scene (MRML), decided here so that the MRML adapter
// (Logic/MRML) translates one to one and decides nothing: which node class, under which
// transform node, with which attributes, and an image's volume geometry.
enum class SlicerNodeClass {
  kNone,             // not a node of its own: frames (the root is Slicer's world) and scalars
  kLinearTransform,  // vtkMRMLLinearTransformNode
  kScalarVolume,     // vtkMRMLScalarVolumeNode: a grey B-scan
  kVectorVolume,     // vtkMRMLVectorVolumeNode: an RGB frame (the Overlay), 3 components
  kText,             // vtkMRMLTextNode: EMTrustStatus, the JSON of the latest update
};
const char* ToString(SlicerNodeClass type);  // the MRML class name; "" for kNone

// The prefix of EMTrust's node attributes ("EMTrust.State", ...), as Slicer modules namespace
// theirs.
inline constexpr const char* kSlicerAttributePrefix = "EMTrust.";

struct SlicerNodePlan {
  SlicerNodeClass type = SlicerNodeClass::kNone;
  std::string name;             // the node's name, the contract name (SceneNode::name)
  std::string parentTransform;  // the transform node it is under; empty: the world (Tracker)
  Eigen::Matrix4d toParent = Eigen::Matrix4d::Identity();  // kLinearTransform
  // Volumes: voxel (i, j, 0) to the parent transform's frame (world without one), as MRML's
  // IJKToRAS: pixel (i, j) of a placed B-scan at (i·sx, j·sy, 0) mm of the Image frame, which
  // ImageToTracker maps to the tracker frame; an unplaced frame (the Overlay) at (i·sx, j·sy, 0).
  Eigen::Matrix4d ijkToParent = Eigen::Matrix4d::Identity();
  int components = 1;  // volumes: 1 grey, 3 RGB
  std::string text;    // kText
  // Every node's "EMTrust.Origin" (output, upstream, calibration, truth), "EMTrust.Time_s" and
  // "EMTrust.Updates"; outputs and the status text also the latest update's "EMTrust.State",
  // "EMTrust.Reason", "EMTrust.Distrust", "EMTrust.DistrustTranslation_mm",
  // "EMTrust.DistrustRotation_deg", "EMTrust.TipDistrust_mm" and "EMTrust.TipFusedSigma_mm"
  // (with a bending calibration; empty values while there are none), so that Python scripts
  // and other modules read them off any output node.
  std::vector<std::pair<std::string, std::string>> attributes;
};

// The plan of `node` as `model` holds it now (its parent's kind and the latest state are looked
// up there). The host's thread, like the rest of SceneModel's reading side.
SlicerNodePlan PlanSlicerNode(const SceneModel& model, const SceneNode& node);

// A volume's voxel (i, j, 0) to its parent transform's frame (SlicerNodePlan::ijkToParent): the
// pixel's point in the image frame, and for a placed image its own pose relative to the parent's
// latest in `model`. The parent moves with every EM sample, the image only with its frame: each
// time the parent moves, this keeps the voxels where the frame was taken.
Eigen::Matrix4d IjkToParent(const SceneModel& model, const NodeImage& image,
                            const std::string& parentTransform);

}  // namespace emtrust
