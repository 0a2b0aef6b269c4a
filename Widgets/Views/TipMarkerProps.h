#pragma once

#include <vtkActor2D.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <optional>

#include "Core/Geometry/RigidTransform.h"
#include "Scene/SceneStyle.h"

namespace emtrust::views {

// The measured tip, its corrections and the simulator's truth side by side (TipMarkerStyles):
// a flat marker of its own shape and colour at each tip's position, a dozen pixels across at any
// zoom and drawn over the scene, so that neither distance nor the transducer's surface, on which
// the sensor sits, hides it; and a legend of those present.
class TipMarkerProps {
 public:
  using Poses = std::array<std::optional<Rigid3>, kTipMarkers>;  // in TipMarkerStyles' order

  explicit TipMarkerProps(vtkRenderer* renderer);

  void Update(const Poses& poses);

 private:
  struct Marker {
    vtkSmartPointer<vtkPolyData> symbol;  // in pixels about the tip's place on the screen
    vtkNew<vtkPolyDataMapper2D> mapper;
    vtkNew<vtkActor2D> actor;
  };
  void ListInLegend(const std::array<bool, kTipMarkers>& present);

  std::array<Marker, kTipMarkers> markers_;
  std::array<bool, kTipMarkers> listed_{};
  vtkNew<vtkLegendBoxActor> legend_;
};

}  // namespace emtrust::views
