#pragma once

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <optional>

#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Views/TubeMesh.h"

namespace emtrust::views {

// The transducer in the 3D view: its rigid shaft ending at the shaft sensor, the flexible
// section bent to the tip's pose, and the rigid tip, as three tubes round TransducerCentreLine.
class TransducerProp {
 public:
  explicit TransducerProp(vtkRenderer* renderer);

  void SetShape(const TransducerShape& shape) { shape_ = shape; }
  // Hidden until both sensors' poses are known.
  void Update(const std::optional<Rigid3>& shaftToTracker,
              const std::optional<Rigid3>& tipToTracker);

 private:
  struct Section {
    Section(int rings, bool capStart, bool capEnd, const SceneColour& colour);
    TubeMesh mesh;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
  };

  TransducerShape shape_;
  Section shaft_;
  Section bend_;
  Section tip_;
};

}  // namespace emtrust::views
