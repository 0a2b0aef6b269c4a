#pragma once

#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <Eigen/Core>
#include <string>

#include "IGTL/Messages.h"

class vtkMRMLScene;

namespace emtrust::testing {

vtkNew<vtkMatrix4x4> ToVtk(const Eigen::Matrix4d& matrix);

// What Slicer's OpenIGTLinkIF does with a message it receives: the node of the device's name,
// made at its first message, then only modified — a TRANSFORM's matrix to its parent; an IMAGE's
// voxels and IJK to RAS (the image's pose times its spacing) in a scalar volume node.
class OpenIgtLinkIfNodes {
 public:
  explicit OpenIgtLinkIfNodes(vtkMRMLScene* scene) : scene_(scene) {}
  void Receive(const Message& message);
  void Receive(const ImageMessage& image);

 private:
  vtkMRMLScene* scene_;
};

}  // namespace emtrust::testing
