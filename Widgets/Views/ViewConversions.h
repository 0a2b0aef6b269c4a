#pragma once

// Small conversions from the scene's values to VTK's, for the views' sources only.
#include <vtkMatrix4x4.h>
#include <vtkProperty.h>

#include "Core/Geometry/RigidTransform.h"
#include "Scene/SceneStyle.h"
#include "Vision/BScanOverlay.h"

namespace emtrust::views {

inline void SetPose(const Rigid3& pose, vtkMatrix4x4* matrix) {
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      matrix->SetElement(row, column, pose.matrix()(row, column));
    }
  }
}

inline void SetColour(const SceneColour& colour, vtkProperty* property) {
  property->SetColor(colour.red / 255.0, colour.green / 255.0, colour.blue / 255.0);
}

// A device's surface under the view's one light, the headlight: some ambient light so that no
// face turned from the viewer goes black (a light kit's four lights did that too, at a third
// more of a frame's cost with Mesa's software renderer), and a little shine.
inline void SetSurface(const SceneColour& colour, vtkProperty* property) {
  SetColour(colour, property);
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.25);
  property->SetSpecularPower(20.0);
}

inline void SetColour(const OutlineStyle& style, vtkProperty* property) {
  property->SetColor(style.red / 255.0, style.green / 255.0, style.blue / 255.0);
}

}  // namespace emtrust::views
