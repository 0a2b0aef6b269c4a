#include "MRML/MrmlSceneReport.h"

#include <vtkImageData.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLVolumeNode.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <string>

namespace emtrust {

namespace {

nlohmann::json Rows(vtkMatrix4x4* matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back({matrix->GetElement(r, 0), matrix->GetElement(r, 1), matrix->GetElement(r, 2),
                    matrix->GetElement(r, 3)});
  }
  return rows;
}

nlohmann::json Attributes(vtkMRMLNode* node) {
  nlohmann::json attributes = nlohmann::json::object();
  for (const std::string& name : node->GetAttributeNames()) {
    const char* value = node->GetAttribute(name.c_str());
    attributes[name] = value ? value : "";
  }
  return attributes;
}

void AddGeometry(vtkMRMLNode* node, nlohmann::json* entry) {
  if (auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(node)) {
    vtkNew<vtkMatrix4x4> toParent;
    transform->GetMatrixTransformToParent(toParent);
    (*entry)["MatrixToParent"] = Rows(toParent);
  }
  if (auto* volume = vtkMRMLVolumeNode::SafeDownCast(node)) {
    vtkNew<vtkMatrix4x4> ijkToRas;
    volume->GetIJKToRASMatrix(ijkToRas);
    (*entry)["IJKToRAS"] = Rows(ijkToRas);
    const double* spacing = volume->GetSpacing();
    (*entry)["Spacing"] = {spacing[0], spacing[1], spacing[2]};
    if (vtkImageData* data = volume->GetImageData()) {
      int dims[3];
      data->GetDimensions(dims);
      (*entry)["Dimensions"] = {dims[0], dims[1], dims[2]};
      (*entry)["Components"] = data->GetNumberOfScalarComponents();
    }
  }
}

}  // namespace

nlohmann::json SceneNodesReport(vtkMRMLScene* scene) {
  nlohmann::json nodes = nlohmann::json::object();
  for (int i = 0; i < scene->GetNumberOfNodes(); ++i) {
    vtkMRMLNode* node = scene->GetNthNode(i);
    if (!node) continue;
    const std::string name = node->GetName() ? node->GetName() : "";
    const std::string id = node->GetID() ? node->GetID() : "";
    nlohmann::json entry = {{"Class", node->GetClassName()},
                            {"ID", id},
                            {"Attributes", Attributes(node)},
                            {"Parent", nullptr}};
    if (auto* transformable = vtkMRMLTransformableNode::SafeDownCast(node)) {
      if (vtkMRMLTransformNode* parent = transformable->GetParentTransformNode()) {
        entry["Parent"] = parent->GetName() ? parent->GetName() : "";
      }
    }
    AddGeometry(node, &entry);
    nodes[nodes.contains(name) ? name + " (" + id + ")" : name] = std::move(entry);
  }
  return nodes;
}

}  // namespace emtrust
