#include "Views/FieldGeneratorProp.h"

#include <vtkProperty.h>

#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Views/ViewConversions.h"

namespace emtrust::views {

FieldGeneratorProp::FieldGeneratorProp(vtkRenderer* renderer) {
  const Box box = FieldGeneratorBox();
  shape_->SetBounds(box.min_mm.x(), box.max_mm.x(), box.min_mm.y(), box.max_mm.y(), box.min_mm.z(),
                    box.max_mm.z());
  mapper_->SetInputConnection(shape_->GetOutputPort());
  actor_->SetMapper(mapper_);
  actor_->SetUserMatrix(emTrackerToTracker_);
  SetSurface(scene_colours::kFieldGenerator, actor_->GetProperty());
  actor_->VisibilityOff();
  renderer->AddActor(actor_);
}

void FieldGeneratorProp::Update(const std::optional<Rigid3>& emTrackerToTracker) {
  actor_->SetVisibility(emTrackerToTracker.has_value());
  if (emTrackerToTracker) SetPose(*emTrackerToTracker, emTrackerToTracker_);
}

}  // namespace emtrust::views
