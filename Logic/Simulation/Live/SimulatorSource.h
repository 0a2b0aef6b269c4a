#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "IGTL/Devices/DeviceSource.h"
#include "Simulation/Live/WorldImaging.h"
#include "Simulation/World/DeviceClock.h"

namespace emtrust::world {

// The simulator as a live device set for `emtrust devices` (PLUS's device Type
// "EMTrustSimulator"): the scenario runs for ever, starting over at its end, and each device
// delivers its samples at its own rate and latency (the optical tracker's five bodies, the EM
// tracker's sensors, the B-scans as frame "Image", the laparoscope video as frame "Video").
// Next() gives the devices' samples merged in the order of their timestamps (true time +
// latency + jitter, on a clock that starts at 0 and keeps counting over the loops), so the
// streamer, which sends each at its timestamp, delivers them in real time. A hidden optical
// body or an EM sensor the tracker cannot solve comes as an invalid transform, which a
// SendValidTransformsOnly server leaves out. Images are rendered when their sample is taken,
// into fresh buffers that the messages then share.
//
// Served, its devices are lanes of their own (TakeLanes), as a PlusServer's devices acquire on
// threads of their own: a frame being rendered holds up no tracker's sample.
class SimulatorSource : public DeviceSource {
 public:
  // Throws InputError for an unknown scenario.
  SimulatorSource(const WorldConfig& config, const std::string& scenario, std::uint64_t seed,
                  std::optional<VideoSize> video = {});

  std::vector<std::string> TransformNames() const override;
  std::vector<std::string> ImageFrames() const override;
  std::optional<DeviceSample> Next() override;
  // The optical tracker, the EM tracker, the ultrasound scanner and the laparoscope, each a
  // source of its own samples only, sharing this one's world; this one then gives none.
  std::vector<std::unique_ptr<DeviceSource>> TakeLanes() override;

  const World& world() const { return *world_; }

 private:
  enum Device { kOptical, kEm, kUltrasound, kLaparoscope, kDeviceCount };
  struct Stream {
    Stream(const StreamClock& c, Random j)
        : clock(c), jitter(std::move(j)), next(NthSampleTime(clock, 0, jitter)) {}
    StreamClock clock;
    Random jitter;
    long index = 0;
    SampleTime next;  // live clock: true time keeps counting over the loops
  };

  // One device's lane of `whole`.
  SimulatorSource(const SimulatorSource& whole, Device device);

  // The sample time inside the scenario's loop, as the world takes it.
  SampleTime InLoop(const SampleTime& live) const;
  DeviceSample TakeOptical(const SampleTime& live);
  DeviceSample TakeEm(const SampleTime& live);
  DeviceSample TakeBScan(const SampleTime& live) const;
  DeviceSample TakeVideo(const SampleTime& live) const;

  // Shared by the lanes, which only read them (Truth and rendering are const).
  std::shared_ptr<const World> world_;
  std::shared_ptr<const WorldImaging> imaging_;
  Random opticalNoise_;
  Random emNoise_;
  std::array<Stream, kDeviceCount> streams_;
  std::array<bool, kDeviceCount> serves_{true, true, true, true};
};

}  // namespace emtrust::world
