#include "MRML/MrmlSceneWriter.h"

#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLTextNode.h>
#include <vtkMRMLVectorVolumeNode.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <map>

#include "Scene/SceneModel.h"
#include "Scene/SlicerNodes.h"

namespace emtrust {

namespace {

vtkNew<vtkMatrix4x4> ToVtk(const Eigen::Matrix4d& matrix) {
  vtkNew<vtkMatrix4x4> vtk;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) vtk->SetElement(r, c, matrix(r, c));
  }
  return vtk;
}

vtkSmartPointer<vtkMRMLNode> NewNode(SlicerNodeClass type) {
  switch (type) {
    case SlicerNodeClass::kLinearTransform:
      return vtkSmartPointer<vtkMRMLLinearTransformNode>::New();
    case SlicerNodeClass::kScalarVolume:
      return vtkSmartPointer<vtkMRMLScalarVolumeNode>::New();
    case SlicerNodeClass::kVectorVolume:
      return vtkSmartPointer<vtkMRMLVectorVolumeNode>::New();
    case SlicerNodeClass::kText:
      return vtkSmartPointer<vtkMRMLTextNode>::New();
    case SlicerNodeClass::kNone:
      break;
  }
  return nullptr;
}

const std::string kOriginAttribute = std::string(kSlicerAttributePrefix) + "Origin";
const std::string kTimeAttribute = std::string(kSlicerAttributePrefix) + "Time_s";
const std::string kUpdatesAttribute = std::string(kSlicerAttributePrefix) + "Updates";

}  // namespace

class MrmlSceneWriter::Impl {
 public:
  Impl(SceneModel* model, vtkMRMLScene* scene) : model_(model), scene_(scene) {
    observer_ = model_->Observe("", [this](const SceneNode& node) { Write(node); });
    for (const std::string& name : model_->NodeNames()) {
      if (const std::optional<SceneNode> node = model_->Node(name)) Write(*node);
    }
  }
  ~Impl() { model_->Unobserve(observer_); }

  vtkMRMLNode* NodeFor(const std::string& name) const {
    const auto found = nodes_.find(name);
    return found == nodes_.end() ? nullptr : found->second.node.GetPointer();
  }
  std::size_t created() const { return nodes_.size(); }

 private:
  struct Written {
    vtkSmartPointer<vtkMRMLNode> node;
    std::shared_ptr<const NodeImage> pixels;  // held while the volume's array points into it
    bool foreign = false;         // another's node of that name (OpenIGTLinkIF's): only a parent
    std::string parentTransform;  // a volume's, whose moves re-place its voxels
    bool output = false;          // one of EMTrust's outputs: it carries the latest state
  };

  void Write(const SceneNode& node) {
    const SlicerNodePlan plan = PlanSlicerNode(*model_, node);
    if (plan.type == SlicerNodeClass::kNone) return;
    Written& written = FindOrCreate(plan.name, plan.type);
    if (written.foreign) return;
    vtkMRMLNode* mrml = written.node;
    const int wasModifying = mrml->StartModify();
    for (const auto& [key, value] : plan.attributes) {
      mrml->SetAttribute(key.c_str(), value.c_str());
      if (key == kOriginAttribute) written.output = value == ToString(NodeOrigin::kOutput);
    }
    SetParent(plan, mrml);
    if (auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(mrml)) {
      transform->SetMatrixTransformToParent(ToVtk(plan.toParent));
      KeepVolumesInPlaceUnder(plan.name);
    } else if (auto* text = vtkMRMLTextNode::SafeDownCast(mrml)) {
      text->SetText(plan.text);
    } else if (auto* volume = vtkMRMLScalarVolumeNode::SafeDownCast(mrml)) {
      if (node.image) WriteVolume(plan, node.image, volume, &written);
    }
    mrml->EndModify(wasModifying);
    if (plan.name == scene::kStatus) ShareStateWithOutputs(plan);
  }

  // Every output carries the latest update's state, also when its own value did not change with
  // it (TipToTracker keeps the last trusted pose while the state is UNKNOWN: its EMTrust.State
  // says so, instead of the state it was last written with).
  void ShareStateWithOutputs(const SlicerNodePlan& status) {
    for (auto& [name, written] : nodes_) {
      if (written.foreign || !written.output || name == status.name) continue;
      const int wasModifying = written.node->StartModify();
      for (const auto& [key, value] : status.attributes) {
        if (key == kOriginAttribute || key == kTimeAttribute || key == kUpdatesAttribute) continue;
        const char* current = written.node->GetAttribute(key.c_str());
        if (!current || value != current) written.node->SetAttribute(key.c_str(), value.c_str());
      }
      written.node->EndModify(wasModifying);
    }
  }

  // A B-scan's parent (ImageToTracker) moves with each EM sample, its pixels with each frame: the
  // voxels stay where their frame was taken until the next one comes.
  void KeepVolumesInPlaceUnder(const std::string& parent) {
    for (auto& [name, written] : nodes_) {
      if (!written.pixels || written.parentTransform != parent) continue;
      auto* volume = vtkMRMLScalarVolumeNode::SafeDownCast(written.node);
      if (volume) volume->SetIJKToRASMatrix(ToVtk(IjkToParent(*model_, *written.pixels, parent)));
    }
  }

  // The parent's node is made as a transform node when its value has not come yet.
  void SetParent(const SlicerNodePlan& plan, vtkMRMLNode* mrml) {
    auto* transformable = vtkMRMLTransformableNode::SafeDownCast(mrml);
    if (!transformable) return;
    const char* parentId = nullptr;
    if (!plan.parentTransform.empty()) {
      parentId =
          FindOrCreate(plan.parentTransform, SlicerNodeClass::kLinearTransform).node->GetID();
    }
    const char* current = transformable->GetTransformNodeID();
    const bool same =
        (!parentId && !current) || (parentId && current && std::string(parentId) == current);
    if (!same) transformable->SetAndObserveTransformNodeID(parentId);
  }

  // Points the volume's voxels at the frame's pixels (no copy); the geometry from the plan. The
  // voxels are in place before the volume sees new image data: its display node reads them.
  void WriteVolume(const SlicerNodePlan& plan, const std::shared_ptr<const NodeImage>& image,
                   vtkMRMLScalarVolumeNode* volume, Written* written) {
    vtkImageData* data = volume->GetImageData();
    int dims[3] = {0, 0, 0};
    if (data) data->GetDimensions(dims);
    const bool sameShape = data && dims[0] == image->width && dims[1] == image->height &&
                           data->GetNumberOfScalarComponents() == plan.components;
    vtkSmartPointer<vtkImageData> target = data;
    if (!sameShape) {
      target = vtkSmartPointer<vtkImageData>::New();
      target->SetDimensions(image->width, image->height, 1);
    }
    vtkNew<vtkUnsignedCharArray> voxels;
    voxels->SetNumberOfComponents(plan.components);
    // save = 1: the array never frees the model's buffer, which `written->pixels` holds.
    voxels->SetArray(const_cast<unsigned char*>(image->pixels.data()),
                     vtkIdType(image->width) * image->height * plan.components, 1);
    target->GetPointData()->SetScalars(voxels);
    written->pixels = image;
    written->parentTransform = plan.parentTransform;
    volume->SetIJKToRASMatrix(ToVtk(plan.ijkToParent));
    if (sameShape) {
      target->Modified();
    } else {
      volume->SetAndObserveImageData(target);
    }
  }

  // A node of that name and class already in the scene is ours when it carries our attributes
  // (a scene saved and loaded again), else another's: the input's, which OpenIGTLinkIF fills
  // and the writer must never write back into.
  Written& FindOrCreate(const std::string& name, SlicerNodeClass type) {
    auto found = nodes_.find(name);
    if (found != nodes_.end()) return found->second;
    vtkMRMLNode* existing = scene_->GetFirstNode(name.c_str(), ToString(type));
    if (existing) {
      const bool ours = existing->GetAttribute(kOriginAttribute.c_str()) != nullptr;
      return nodes_.emplace(name, Written{existing, nullptr, !ours, {}, false}).first->second;
    }
    vtkSmartPointer<vtkMRMLNode> node = NewNode(type);
    node->SetName(name.c_str());
    scene_->AddNode(node);
    if (auto* displayable = vtkMRMLDisplayableNode::SafeDownCast(node)) {
      displayable->CreateDefaultDisplayNodes();
    }
    return nodes_.emplace(name, Written{node, nullptr, false, {}, false}).first->second;
  }

  SceneModel* model_;
  vtkMRMLScene* scene_;
  int observer_ = 0;
  std::map<std::string, Written> nodes_;
};

MrmlSceneWriter::MrmlSceneWriter(SceneModel* model, vtkMRMLScene* scene)
    : impl_(std::make_unique<Impl>(model, scene)) {}
MrmlSceneWriter::~MrmlSceneWriter() = default;

vtkMRMLNode* MrmlSceneWriter::NodeFor(const std::string& name) const {
  return impl_->NodeFor(name);
}
std::size_t MrmlSceneWriter::nodesCreated() const { return impl_->created(); }

}  // namespace emtrust
