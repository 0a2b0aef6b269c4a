#include "Host/SimulatorCalibration.h"

#include "Simulation/World/TrueCalibration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust {

namespace {
constexpr double kFalseAlarmRate = 0.01;  // `emtrust simulate --false-alarm-rate`'s default
}

std::string DefaultSimulatorConfig() { return EMTRUST_SIMULATOR_CONFIG; }

PlusConfiguration SimulatorCalibration(const std::string& simulatorConfig) {
  PlusConfiguration configuration = PlusConfiguration::Parse("<PlusConfiguration version=\"2.1\"/>",
                                                             "the simulator's true calibration");
  world::WriteTrueCalibration(world::ReadWorldConfig(PlusConfiguration::Load(simulatorConfig)),
                              kFalseAlarmRate, &configuration);
  return configuration;
}

}  // namespace emtrust
