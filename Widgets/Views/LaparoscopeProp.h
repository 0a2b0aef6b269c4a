#pragma once

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <optional>

#include "Core/Geometry/RigidTransform.h"
#include "Views/TubeMesh.h"
#include "Vision/CameraModel.h"

namespace emtrust::views {

// The laparoscope in the 3D view: its camera head (at LapBody, the optical body on it), the
// telescope from the head to the camera centre, and the camera's view pyramid (CameraFrustum:
// the calibrated camera's, or a nominal 70° laparoscope's).
class LaparoscopeProp {
 public:
  explicit LaparoscopeProp(vtkRenderer* renderer);

  // nullptr: the nominal laparoscope.
  void SetCamera(const CameraModel* camera);
  // Hidden until both poses are known.
  void Update(const std::optional<Rigid3>& lapBodyToTracker,
              const std::optional<Rigid3>& cameraToTracker);

 private:
  vtkNew<vtkMatrix4x4> lapBodyToTracker_;
  vtkNew<vtkMatrix4x4> cameraToTracker_;
  vtkNew<vtkCubeSource> headShape_;
  vtkNew<vtkPolyDataMapper> headMapper_;
  vtkNew<vtkActor> head_;
  TubeMesh telescopeMesh_;
  vtkNew<vtkPolyDataMapper> telescopeMapper_;
  vtkNew<vtkActor> telescope_;
  vtkNew<vtkPolyData> frustumLines_;
  vtkNew<vtkPolyDataMapper> frustumMapper_;
  vtkNew<vtkActor> frustum_;
};

}  // namespace emtrust::views
