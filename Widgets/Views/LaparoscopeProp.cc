#include "Views/LaparoscopeProp.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Views/ViewConversions.h"

namespace emtrust::views {

namespace {
constexpr double kHead_mm = 30.0;
constexpr double kTelescopeDiameter_mm = 10.0;
}  // namespace

LaparoscopeProp::LaparoscopeProp(vtkRenderer* renderer) : telescopeMesh_(2, 24, true, true) {
  headShape_->SetXLength(kHead_mm);
  headShape_->SetYLength(kHead_mm);
  headShape_->SetZLength(kHead_mm);
  headMapper_->SetInputConnection(headShape_->GetOutputPort());
  head_->SetMapper(headMapper_);
  head_->SetUserMatrix(lapBodyToTracker_);
  telescopeMapper_->SetInputData(telescopeMesh_.polyData());
  telescope_->SetMapper(telescopeMapper_);
  frustumMapper_->SetInputData(frustumLines_);
  frustum_->SetMapper(frustumMapper_);
  frustum_->SetUserMatrix(cameraToTracker_);
  frustum_->GetProperty()->LightingOff();
  frustum_->GetProperty()->SetLineWidth(2.0);
  SetColour(scene_colours::kFrustum, frustum_->GetProperty());
  for (vtkActor* actor : {head_.Get(), telescope_.Get()}) {
    SetSurface(scene_colours::kLaparoscope, actor->GetProperty());
  }
  for (vtkActor* actor : {head_.Get(), telescope_.Get(), frustum_.Get()}) {
    actor->VisibilityOff();
    renderer->AddActor(actor);
  }
  SetCamera(nullptr);
}

// The pyramid's lines: from the camera centre to each corner, and round the far rectangle.
void LaparoscopeProp::SetCamera(const CameraModel* camera) {
  const Frustum pyramid = CameraFrustum(camera, kFrustumDepth_mm);
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(pyramid.apex_mm.data());
  for (const Eigen::Vector3d& corner : pyramid.corners_mm) points->InsertNextPoint(corner.data());
  vtkNew<vtkCellArray> lines;
  for (vtkIdType corner = 1; corner <= 4; ++corner) {
    const vtkIdType ray[2] = {0, corner};
    lines->InsertNextCell(2, ray);
    const vtkIdType edge[2] = {corner, corner % 4 + 1};
    lines->InsertNextCell(2, edge);
  }
  frustumLines_->SetPoints(points);
  frustumLines_->SetLines(lines);
}

void LaparoscopeProp::Update(const std::optional<Rigid3>& lapBodyToTracker,
                             const std::optional<Rigid3>& cameraToTracker) {
  const bool known = lapBodyToTracker && cameraToTracker;
  for (vtkActor* actor : {head_.Get(), telescope_.Get(), frustum_.Get()}) {
    actor->SetVisibility(known);
  }
  if (!known) return;
  SetPose(*lapBodyToTracker, lapBodyToTracker_);
  SetPose(*cameraToTracker, cameraToTracker_);
  const Eigen::Vector3d ends[2] = {lapBodyToTracker->translation(), cameraToTracker->translation()};
  // A camera calibrated at its body (no telescope between) has no tube to draw.
  telescope_->SetVisibility((ends[1] - ends[0]).norm() > kTelescopeDiameter_mm);
  telescopeMesh_.Update(ends, 0.5 * kTelescopeDiameter_mm);
}

}  // namespace emtrust::views
