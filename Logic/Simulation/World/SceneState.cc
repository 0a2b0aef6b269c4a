#include "Simulation/World/SceneState.h"

namespace emtrust::world {

std::string_view ToString(OpticalBody body) {
  switch (body) {
    case OpticalBody::kShaftBody:
      return "ShaftBody";
    case OpticalBody::kEmBody:
      return "EmBody";
    case OpticalBody::kLapBody:
      return "LapBody";
    case OpticalBody::kTelescope:
      return "Telescope";
    case OpticalBody::kTipBody:
      return "TipBody";
  }
  return "";
}

const char* DistortionLabel(const SceneState& scene) {
  if (!scene.rods.empty()) return "dynamic";
  return scene.plate ? "static" : "none";
}

}  // namespace emtrust::world
