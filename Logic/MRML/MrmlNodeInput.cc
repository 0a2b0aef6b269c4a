#include "MRML/MrmlNodeInput.h"

#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

namespace {

Eigen::Matrix4d FromVtk(vtkMatrix4x4* vtk) {
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix(r, c) = vtk->GetElement(r, c);
  }
  return matrix;
}

bool Contains(const std::vector<std::string>& names, const char* name) {
  return name && std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

class MrmlNodeInput::Impl {
 public:
  Impl(vtkMRMLScene* scene, Names names, Sink sink, Clock clock, MessageTime messageTime)
      : scene_(scene),
        names_(std::move(names)),
        sink_(std::move(sink)),
        clock_(std::move(clock)),
        messageTime_(std::move(messageTime)) {
    callback_->SetClientData(this);
    callback_->SetCallback(&Impl::OnEvent);
    scene_->AddObserver(vtkMRMLScene::NodeAddedEvent, callback_);
    scene_->AddObserver(vtkMRMLScene::NodeRemovedEvent, callback_);
    for (int i = 0; i < scene_->GetNumberOfNodes(); ++i) Watch(scene_->GetNthNode(i));
  }
  ~Impl() {
    scene_->RemoveObserver(callback_);
    for (auto& [node, tag] : watched_) node->RemoveObserver(tag);
  }

  std::uint64_t forwarded = 0;
  std::uint64_t messageStamped = 0;
  std::uint64_t skipped = 0;
  std::string lastError;

 private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* self, void* data) {
    auto* impl = static_cast<Impl*>(self);
    if (event == vtkMRMLScene::NodeAddedEvent) {
      impl->Watch(static_cast<vtkMRMLNode*>(data));
    } else if (event == vtkMRMLScene::NodeRemovedEvent) {
      impl->Unwatch(static_cast<vtkMRMLNode*>(data));
    } else {
      impl->Forward(vtkMRMLNode::SafeDownCast(caller));
    }
  }

  void Watch(vtkMRMLNode* node) {
    if (!node || watched_.count(node)) return;
    unsigned long event = 0;
    if (vtkMRMLLinearTransformNode::SafeDownCast(node) &&
        Contains(names_.transforms, node->GetName())) {
      event = vtkMRMLTransformableNode::TransformModifiedEvent;
    } else if (vtkMRMLScalarVolumeNode::SafeDownCast(node) &&
               Contains(names_.images, node->GetName())) {
      event = vtkMRMLVolumeNode::ImageDataModifiedEvent;
    }
    if (event == 0) return;
    watched_[node] = node->AddObserver(event, callback_);
  }

  void Unwatch(vtkMRMLNode* node) {
    const auto found = watched_.find(node);
    if (found == watched_.end()) return;
    node->RemoveObserver(found->second);
    watched_.erase(found);
  }

  // The stamp of a modification: its message's own time, else its burst's first time (see
  // MrmlNodeInput).
  double Stamp(vtkMRMLNode* node) {
    if (messageTime_) {
      if (const std::optional<double> sent_s = messageTime_(node)) {
        ++messageStamped;
        return *sent_s;
      }
    }
    const double now_s = clock_();
    if (now_s - burstStart_s_ > kBurst_s || burstNodes_.count(node) > 0) {
      burstStart_s_ = now_s;
      burstNodes_.clear();
    }
    burstNodes_.insert(node);
    return burstStart_s_;
  }

  void Forward(vtkMRMLNode* node) {
    if (!node) return;
    const double now_s = Stamp(node);
    if (auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(node)) {
      ForwardTransform(transform, now_s);
    } else if (auto* volume = vtkMRMLScalarVolumeNode::SafeDownCast(node)) {
      ForwardImage(volume, now_s);
    }
  }

  void ForwardTransform(vtkMRMLLinearTransformNode* node, double now_s) {
    vtkNew<vtkMatrix4x4> toParent;
    node->GetMatrixTransformToParent(toParent);
    TransformMessage message;
    message.deviceName = node->GetName();
    message.timestamp_s = now_s;
    RigidCheck check;
    if (!TryMakeRigid(FromVtk(toParent), {}, &message.transform, &check)) {
      Skip(message.deviceName + ": the matrix is not a rigid transform");
      return;
    }
    sink_(std::move(message));
    ++forwarded;
  }

  // The volume's voxels and geometry as the IMAGE they came in: IJK to RAS is the image frame
  // (origin at the first voxel, unscaled axes) times the spacing.
  void ForwardImage(vtkMRMLScalarVolumeNode* node, double now_s) {
    vtkImageData* data = node->GetImageData();
    if (!data) return;
    const int components = data->GetNumberOfScalarComponents();
    int dims[3];
    data->GetDimensions(dims);
    if (data->GetScalarType() != VTK_UNSIGNED_CHAR || (components != 1 && components != 3) ||
        dims[2] != 1) {
      Skip(std::string(node->GetName()) + ": expected a 2D 8-bit grey or RGB volume");
      return;
    }
    ImageMessage message;
    message.deviceName = node->GetName();
    message.timestamp_s = now_s;
    message.format = components == 3 ? PixelFormat::kRgb8 : PixelFormat::kGray8;
    message.width = dims[0];
    message.height = dims[1];
    const double* spacing = node->GetSpacing();
    message.spacing_mm = Eigen::Vector3d(spacing[0], spacing[1], spacing[2]);
    vtkNew<vtkMatrix4x4> ijkToRas;
    node->GetIJKToRASMatrix(ijkToRas);
    Eigen::Matrix4d imageToReference = FromVtk(ijkToRas);
    for (int axis = 0; axis < 3; ++axis) imageToReference.col(axis) /= spacing[axis];
    RigidCheck check;
    if (!TryMakeRigid(imageToReference, {}, &message.imageToReference, &check)) {
      Skip(message.deviceName + ": the IJK-to-RAS directions are not a rotation");
      return;
    }
    const std::size_t bytes = std::size_t(dims[0]) * dims[1] * components;
    message.pixels.resize(bytes);  // the pipeline keeps its own: MRML may change these any time
    std::memcpy(message.pixels.data(), data->GetScalarPointer(), bytes);
    sink_(std::move(message));
    ++forwarded;
  }

  void Skip(std::string reason) {
    ++skipped;
    lastError = std::move(reason);
  }

  vtkMRMLScene* scene_;
  const Names names_;
  const Sink sink_;
  const Clock clock_;
  const MessageTime messageTime_;
  vtkNew<vtkCallbackCommand> callback_;
  std::map<vtkSmartPointer<vtkMRMLNode>, unsigned long> watched_;
  double burstStart_s_ = -std::numeric_limits<double>::infinity();
  std::set<vtkMRMLNode*> burstNodes_;
};

MrmlNodeInput::MrmlNodeInput(vtkMRMLScene* scene, Names names, Sink sink, Clock clock,
                             MessageTime messageTime)
    : impl_(std::make_unique<Impl>(scene, std::move(names), std::move(sink), std::move(clock),
                                   std::move(messageTime))) {}
MrmlNodeInput::~MrmlNodeInput() = default;

std::uint64_t MrmlNodeInput::forwarded() const { return impl_->forwarded; }
std::uint64_t MrmlNodeInput::messageStamped() const { return impl_->messageStamped; }
std::uint64_t MrmlNodeInput::skipped() const { return impl_->skipped; }
std::string MrmlNodeInput::lastError() const { return impl_->lastError; }

}  // namespace emtrust
