#include "SampleScenes.h"

namespace emtrust::testing {

ToolCylinder SampleTip() {
  ToolCylinder tip;
  tip.base_mm = Eigen::Vector3d(100.0, 35.0, 100.0);
  tip.direction = Eigen::Vector3d(-1.0, -0.35, -0.15).normalized();
  tip.length_mm = 110.0;
  return tip;
}

ToolCylinder SamplePencil() {
  ToolCylinder pencil;
  pencil.base_mm = Eigen::Vector3d(-120.0, -97.0, 138.0);
  pencil.direction = Eigen::Vector3d(0.7, 0.55, -0.2).normalized();
  pencil.length_mm = 158.0;
  pencil.diameter_mm = 7.0;
  pencil.material = ToolMaterial::Pencil();
  return pencil;
}

LaparoscopeScene SampleLaparoscopeScene() {
  LaparoscopeScene scene;
  scene.tip = SampleTip();
  scene.distractor = SamplePencil();
  return scene;
}

}  // namespace emtrust::testing
