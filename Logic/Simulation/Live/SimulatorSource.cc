#include "Simulation/Live/SimulatorSource.h"

#include <cmath>

#include "Core/Geometry/MatrixText.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

DeviceTransform Transform(std::string name, const TrackedPose& pose) {
  return DeviceTransform{std::move(name), pose.pose.matrix(),
                         pose.valid ? TransformStatus::kOk : TransformStatus::kInvalid};
}

// Moves an image's pixels into a buffer the messages share; its rows are packed (Resize).
template <int kChannels>
DeviceImage Shared(const char* frame, PixelFormat format, Image8<kChannels>&& image) {
  DeviceImage shared;
  shared.frame = frame;
  shared.format = format;
  shared.width = image.width;
  shared.height = image.height;
  shared.pixels = std::make_shared<const std::vector<std::uint8_t>>(std::move(image.pixels));
  return shared;
}

}  // namespace

SimulatorSource::SimulatorSource(const WorldConfig& config, const std::string& scenario,
                                 std::uint64_t seed, std::optional<VideoSize> video)
    : world_(std::make_shared<const World>(config, MakeScenario(scenario, config, seed))),
      imaging_(std::make_shared<const WorldImaging>(*world_, seed, video)),
      opticalNoise_(MakeRandom(seed, RandomStream::kOpticalNoise)),
      emNoise_(MakeRandom(seed, RandomStream::kEmNoise)),
      streams_{
          Stream{config.opticalClock, MakeRandom(seed, RandomStream::kOpticalJitter)},
          Stream{config.emClock, MakeRandom(seed, RandomStream::kEmJitter)},
          Stream{config.ultrasound.clock, MakeRandom(seed, RandomStream::kUltrasoundJitter)},
          Stream{config.laparoscope.clock, MakeRandom(seed, RandomStream::kLaparoscopeJitter)}} {}

std::vector<std::string> SimulatorSource::TransformNames() const {
  std::vector<std::string> names;
  for (int body = 0; body < kOpticalBodyCount; ++body) {
    names.push_back(std::string(ToString(OpticalBody(body))) + "ToTracker");
  }
  names.insert(names.end(), {"ShaftToEmTracker", "TipToEmTracker", "CylinderToEmTracker"});
  return names;
}

std::vector<std::string> SimulatorSource::ImageFrames() const { return {"Image", "Video"}; }

SimulatorSource::SimulatorSource(const SimulatorSource& whole, Device device)
    : world_(whole.world_),
      imaging_(whole.imaging_),
      opticalNoise_(whole.opticalNoise_),
      emNoise_(whole.emNoise_),
      streams_(whole.streams_) {
  serves_.fill(false);
  serves_[device] = true;
}

std::vector<std::unique_ptr<DeviceSource>> SimulatorSource::TakeLanes() {
  std::vector<std::unique_ptr<DeviceSource>> lanes;
  for (int d = 0; d < kDeviceCount; ++d) {
    if (serves_[d])
      lanes.push_back(std::unique_ptr<DeviceSource>(new SimulatorSource(*this, Device(d))));
  }
  serves_.fill(false);
  return lanes;
}

std::optional<DeviceSample> SimulatorSource::Next() {
  int device = -1;
  for (int d = 0; d < kDeviceCount; ++d) {
    if (serves_[d] &&
        (device < 0 || streams_[d].next.recorded_s < streams_[device].next.recorded_s)) {
      device = d;
    }
  }
  if (device < 0) return std::nullopt;
  Stream& stream = streams_[device];
  const SampleTime live = stream.next;
  stream.next = NthSampleTime(stream.clock, ++stream.index, stream.jitter);
  switch (Device(device)) {
    case kOptical:
      return TakeOptical(live);
    case kEm:
      return TakeEm(live);
    case kUltrasound:
      return TakeBScan(live);
    default:
      return TakeVideo(live);
  }
}

SampleTime SimulatorSource::InLoop(const SampleTime& live) const {
  return SampleTime{std::fmod(live.true_s, world_->duration_s()), live.recorded_s};
}

DeviceSample SimulatorSource::TakeOptical(const SampleTime& live) {
  const OpticalSample measured = MeasureOptical(*world_, InLoop(live), opticalNoise_);
  DeviceSample sample;
  sample.timestamp_s = live.recorded_s;
  for (int body = 0; body < kOpticalBodyCount; ++body) {
    sample.transforms.push_back(
        Transform(std::string(ToString(OpticalBody(body))) + "ToTracker", measured.bodies[body]));
  }
  return sample;
}

DeviceSample SimulatorSource::TakeEm(const SampleTime& live) {
  const EmSample measured = MeasureEmSample(*world_, InLoop(live), emNoise_);
  DeviceSample sample;
  sample.timestamp_s = live.recorded_s;
  sample.transforms.push_back(Transform("ShaftToEmTracker", measured.shaft));
  sample.transforms.push_back(Transform("TipToEmTracker", measured.tip));
  if (measured.cylinder) {
    sample.transforms.push_back(Transform("CylinderToEmTracker", *measured.cylinder));
  }
  // The ground truth `emtrust simulate` writes into its recordings (TrackingSequence.h).
  sample.truthTransforms = {
      {"TipTrueToTracker", measured.tipTrueToTracker.matrix(), TransformStatus::kOk},
      {"ShaftTrueToTracker", measured.shaftTrueToTracker.matrix(), TransformStatus::kOk}};
  if (measured.tip.valid) {
    sample.truthFields.push_back({"TipError_mm", FormatNumber(measured.tipError_mm)});
  }
  sample.truthFields.push_back({"Distortion", measured.distortion});
  return sample;
}

DeviceSample SimulatorSource::TakeBScan(const SampleTime& live) const {
  Gray8Image bscan;
  imaging_->RenderBScan(world_->Truth(InLoop(live).true_s), bscan);
  DeviceSample sample;
  sample.timestamp_s = live.recorded_s;
  sample.images.push_back(Shared("Image", PixelFormat::kGray8, std::move(bscan)));
  return sample;
}

DeviceSample SimulatorSource::TakeVideo(const SampleTime& live) const {
  Rgb8Image frame;
  imaging_->RenderVideo(world_->Truth(InLoop(live).true_s), frame);
  DeviceSample sample;
  sample.timestamp_s = live.recorded_s;
  sample.images.push_back(Shared("Video", PixelFormat::kRgb8, std::move(frame)));
  return sample;
}

}  // namespace emtrust::world
