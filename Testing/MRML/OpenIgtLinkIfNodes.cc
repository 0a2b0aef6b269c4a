#include "OpenIgtLinkIfNodes.h"

#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>

#include <cstring>

namespace emtrust::testing {

namespace {

template <class NodeClass>
NodeClass* NodeNamed(vtkMRMLScene* scene, const std::string& name) {
  if (auto* found = NodeClass::SafeDownCast(scene->GetFirstNodeByName(name.c_str()))) return found;
  vtkNew<NodeClass> created;
  created->SetName(name.c_str());
  scene->AddNode(created);
  return created;
}

}  // namespace

vtkNew<vtkMatrix4x4> ToVtk(const Eigen::Matrix4d& matrix) {
  vtkNew<vtkMatrix4x4> vtk;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) vtk->SetElement(r, c, matrix(r, c));
  }
  return vtk;
}

void OpenIgtLinkIfNodes::Receive(const Message& message) {
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    auto* node = NodeNamed<vtkMRMLLinearTransformNode>(scene_, transform->deviceName);
    node->SetMatrixTransformToParent(ToVtk(transform->transform.matrix()));
  } else if (const auto* image = std::get_if<ImageMessage>(&message)) {
    Receive(*image);
  }
}

void OpenIgtLinkIfNodes::Receive(const ImageMessage& image) {
  auto* node = NodeNamed<vtkMRMLScalarVolumeNode>(scene_, image.deviceName);
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, ComponentCount(image.format));
  std::memcpy(data->GetScalarPointer(), image.pixels.data(), image.pixels.size());
  Eigen::Matrix4d ijkToRas = image.imageToReference.matrix();
  for (int axis = 0; axis < 3; ++axis) ijkToRas.col(axis) *= image.spacing_mm[axis];
  const int wasModifying = node->StartModify();
  node->SetIJKToRASMatrix(ToVtk(ijkToRas));
  node->SetAndObserveImageData(data);
  node->EndModify(wasModifying);
}

}  // namespace emtrust::testing
