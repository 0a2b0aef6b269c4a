#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "Simulation/EmField/EmFieldScene.h"
#include "Simulation/World/BendingTip.h"

namespace emtrust::world {

// The optical bodies, in the order the recorder keeps them.
enum class OpticalBody { kShaftBody, kEmBody, kLapBody, kTelescope, kTipBody };
inline constexpr int kOpticalBodyCount = 5;
// "ShaftBody", "EmBody", "LapBody", "Telescope", "TipBody".
std::string_view ToString(OpticalBody body);

// What is where at one instant of true time: the scenario's output, before any tracker sees it.
struct SceneState {
  Rigid3 shaftToEmTracker = Rigid3::Identity();  // the transducer, held in the EM volume
  Steering steering;                             // where the steering wheels are
  SteeringTravel travel;  // which way they last turned (the tip lags by its cable slack)
  Rigid3 lapBodyToTracker = Rigid3::Identity();
  double telescope_rad = 0.0;
  bool plate = false;          // the configured plate lies under the working volume
  double plateRaise_mm = 0.0;  // the plate moved this much along its normal, into the volume
  std::vector<Rod> rods;       // EmTracker coordinates
  // The tip-axis calibration cylinder's extra EM sensor, when the cylinder is on the tip.
  std::optional<Rigid3> cylinderToTip;
  std::array<bool, kOpticalBodyCount> visible{true, true, true, true, true};
  // False while the operator moves between stations that are not to be recorded.
  bool recording = true;
  // The part of a calibration session the recorder labels its frames with (field Phase), or
  // nullptr for sessions without parts.
  const char* phase = nullptr;
};

// "none", "static" (the plate only) or "dynamic" (a rod, with or without the plate), the
// labels of the recordings' Distortion field.
const char* DistortionLabel(const SceneState& scene);

}  // namespace emtrust::world
