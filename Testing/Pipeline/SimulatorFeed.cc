#include "Pipeline/SimulatorFeed.h"

#include "IGTL/Devices/PlusServerConfig.h"
#include "Simulation/World/TrueCalibration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust::testing {

std::string SimulatorDeviceSetPath() { return EMTRUST_SIMULATOR_CONFIG; }

SimulatorFeed::SimulatorFeed(const std::string& scenario, std::uint64_t seed)
    : deviceSet_(PlusConfiguration::Load(SimulatorDeviceSetPath())),
      worldConfig_(world::ReadWorldConfig(deviceSet_)),
      // The video is not sent here: the smallest frames cost least to render.
      source_(worldConfig_, scenario, seed, world::VideoSize{16, 16}),
      plan_(ServePlan::FromConfig(LoadPlusServerConfig(SimulatorDeviceSetPath()), source_,
                                  SimulatorDeviceSetPath())) {}

void SimulatorFeed::SendUntil(double until_s,
                              const std::function<void(const TransformMessage&)>& send) {
  while (true) {
    if (!next_) next_ = source_.Next();
    if (next_->timestamp_s >= until_s) return;
    DeviceSample sample = std::move(*next_);
    next_.reset();
    sample.images.clear();
    for (const Message& message : plan_.Messages(sample, kEpoch_s + sample.timestamp_s)) {
      if (const auto* transform = std::get_if<TransformMessage>(&message)) send(*transform);
    }
  }
}

PlusConfiguration SimulatorFeed::TrueCalibrationFile() const {
  PlusConfiguration file = PlusConfiguration::Load(SimulatorDeviceSetPath());
  world::WriteTrueCalibration(worldConfig_, 0.01, &file);
  return file;
}

}  // namespace emtrust::testing
