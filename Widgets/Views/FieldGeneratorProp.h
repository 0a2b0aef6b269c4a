#pragma once

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <optional>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust::views {

// The EM field generator in the 3D view: a box (FieldGeneratorBox) in the EmTracker frame.
class FieldGeneratorProp {
 public:
  explicit FieldGeneratorProp(vtkRenderer* renderer);

  // Hidden until the EmTracker frame is known.
  void Update(const std::optional<Rigid3>& emTrackerToTracker);

 private:
  vtkNew<vtkMatrix4x4> emTrackerToTracker_;
  vtkNew<vtkCubeSource> shape_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
};

}  // namespace emtrust::views
