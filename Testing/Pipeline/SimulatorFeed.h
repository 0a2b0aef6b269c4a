#pragma once

#include <functional>
#include <optional>
#include <string>

#include "IGTL/Devices/ServePlan.h"
#include "IO/Config/PlusConfiguration.h"
#include "Simulation/Live/SimulatorSource.h"

namespace emtrust::testing {

// The live simulator on the project's device set (PlusConfig/PlusDeviceSet_Server_EMTrust_
// Simulator.xml) as `emtrust devices --config` serves it, without sockets: each sample's
// TRANSFORM messages from the server's ServePlan (SendValidTransformsOnly: hidden bodies are not
// sent), stamped as the streamer stamps them, on a UTC-like clock.
class SimulatorFeed {
 public:
  static constexpr double kEpoch_s = 1.7e9;  // the stamp of the simulator's time 0

  SimulatorFeed(const std::string& scenario, std::uint64_t seed);

  // Sends the TRANSFORM messages of the samples taken before `until_s` of simulator time (which
  // goes on counting when the scenario starts over).
  void SendUntil(double until_s, const std::function<void(const TransformMessage&)>& send);

  // The device set with the simulator's true calibration (WriteTrueCalibration, 1 % false
  // alarms), as `emtrust simulate --truth-calibration` writes it.
  PlusConfiguration TrueCalibrationFile() const;
  const world::WorldConfig& worldConfig() const { return worldConfig_; }
  double duration_s() const { return source_.world().duration_s(); }

 private:
  PlusConfiguration deviceSet_;
  world::WorldConfig worldConfig_;
  world::SimulatorSource source_;
  ServePlan plan_;
  std::optional<DeviceSample> next_;
};

// The device-set file in the source tree.
std::string SimulatorDeviceSetPath();

}  // namespace emtrust::testing
