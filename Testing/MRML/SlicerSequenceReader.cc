#include "MRML/SlicerSequenceReader.h"

#include <itkFactoryRegistration.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLLinearTransformSequenceStorageNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSequenceNode.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <deque>

namespace emtrust::testing {
namespace {

Eigen::Matrix4d MatrixOf(vtkMRMLNode* node) {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Constant(std::nan(""));
  auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(node);
  if (!transform) return matrix;
  vtkNew<vtkMatrix4x4> vtk;
  transform->GetMatrixTransformToParent(vtk);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix(r, c) = vtk->GetElement(r, c);
  }
  return matrix;
}

SlicerTransformSequence ItemsOf(vtkMRMLSequenceNode* node) {
  SlicerTransformSequence sequence;
  sequence.nodeName = node->GetName() ? node->GetName() : "";
  for (int i = 0; i < node->GetNumberOfDataNodes(); ++i) {
    sequence.indexValues.push_back(node->GetNthIndexValue(i));
    sequence.matrices.push_back(MatrixOf(node->GetNthDataNode(i)));
  }
  return sequence;
}

}  // namespace

SlicerLoadedSequences ReadWithSlicer(const std::string& path, bool nrrd) {
  // As Slicer's application does once, before any storage node reads.
  static const bool registered = (itk::itkFactoryRegistration(), true);
  (void)registered;
  vtkNew<vtkMRMLScene> scene;
  std::deque<vtkSmartPointer<vtkMRMLSequenceNode>> created;
  std::map<int, std::string> frameNumberToIndexValue;
  std::map<std::string, std::string> imageMetaData;
  SlicerLoadedSequences loaded;
  loaded.createdNodes = vtkMRMLLinearTransformSequenceStorageNode::ReadSequenceFileTransforms(
      path, scene, created, frameNumberToIndexValue, imageMetaData,
      nrrd ? NRRD_SEQUENCE_FILE : METAIMAGE_SEQUENCE_FILE);
  loaded.sceneSequenceNodes = scene->GetNumberOfNodesByClass("vtkMRMLSequenceNode");
  for (const auto& node : created) {
    const char* source = node->GetAttribute("Sequences.Source");
    loaded.bySource[source ? source : ""] = ItemsOf(node);
  }
  return loaded;
}

}  // namespace emtrust::testing
