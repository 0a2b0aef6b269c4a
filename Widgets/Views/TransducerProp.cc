#include "Views/TransducerProp.h"

#include <vtkProperty.h>

#include "Views/ViewConversions.h"

namespace emtrust::views {

namespace {
constexpr int kSides = 32;
}  // namespace

TransducerProp::Section::Section(int rings, bool capStart, bool capEnd, const SceneColour& colour)
    : mesh(rings, kSides, capStart, capEnd) {
  mapper->SetInputData(mesh.polyData());
  actor->SetMapper(mapper);
  SetSurface(colour, actor->GetProperty());
  actor->VisibilityOff();
}

TransducerProp::TransducerProp(vtkRenderer* renderer)
    : shaft_(2, true, false, scene_colours::kShaft),
      bend_(TransducerLine::kBendSegments + 1, false, false, scene_colours::kBend),
      tip_(2, false, true, scene_colours::kTip) {
  for (Section* section : {&shaft_, &bend_, &tip_}) renderer->AddActor(section->actor);
}

void TransducerProp::Update(const std::optional<Rigid3>& shaftToTracker,
                            const std::optional<Rigid3>& tipToTracker) {
  const bool known = shaftToTracker && tipToTracker;
  for (Section* section : {&shaft_, &bend_, &tip_}) section->actor->SetVisibility(known);
  if (!known) return;
  const TransducerLine line = TransducerCentreLine(shape_, *shaftToTracker, *tipToTracker);
  const double radius_mm = 0.5 * shape_.diameter_mm;
  shaft_.mesh.Update(&line.points[0], radius_mm);
  bend_.mesh.Update(&line.points[TransducerLine::kShaftEnd], radius_mm);
  tip_.mesh.Update(&line.points[TransducerLine::kTipBase], radius_mm);
}

}  // namespace emtrust::views
