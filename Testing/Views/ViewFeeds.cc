#include "ViewFeeds.h"

#include "Host/SimulatorCalibration.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "IO/Config/PlusConfiguration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust::testing {

namespace {

constexpr double kSample_s = 0.004;

OnlineSettings TrueSettings() {
  return ReadOnlineSettings(SimulatorCalibration(DefaultSimulatorConfig()),
                            "the simulator's true calibration");
}

}  // namespace

PipelineFeed::PipelineFeed(const OnlineSettings& settings)
    : writer_(model.NewWriter()), pipeline_(settings, writer_.get()) {
  model.SetCalibration(settings);
}

void PipelineFeed::Send(const Message& message, double now_s) {
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    model.SetUpstreamTransform(transform->deviceName, transform->transform, transform->timestamp_s);
  }
  pipeline_.OnMessage(message, now_s);
}

RigFeed::RigFeed() : feed(rig.settings) {}

void RigFeed::Track(double from_s, double duration_s) {
  for (double t = from_s; t < from_s + duration_s - 1e-9; t += kSample_s) {
    for (const Message& m : rig.TrackingSample(t)) feed.Send(m, t);
    feed.Tick(t);
  }
}

void RigFeed::BScan(double time_s, std::uint8_t left, std::uint8_t right) {
  ImageMessage image = rig.BScan(time_s, 100, 80, left);
  for (int y = 0; y < image.height; ++y) {
    for (int x = image.width / 2; x < image.width; ++x) {
      image.pixels[static_cast<std::size_t>(y) * image.width + x] = right;
    }
  }
  feed.Send(image, time_s);
}

void RigFeed::Video(const ImageMessage& frame) { feed.Send(frame, frame.timestamp_s); }

std::vector<ServePlan> SimulatorFeed::PlansOf(const world::SimulatorSource& source) {
  std::vector<ServePlan> plans;
  for (const PlusServerConfig& server : LoadPlusServerConfigs(DefaultSimulatorConfig())) {
    plans.push_back(ServePlan::FromConfig(server, source, DefaultSimulatorConfig()));
  }
  return plans;
}

SimulatorFeed::SimulatorFeed(const std::string& scenario, std::uint64_t seed)
    : source_(world::ReadWorldConfig(PlusConfiguration::Load(DefaultSimulatorConfig())), scenario,
              seed),
      plans_(PlansOf(source_)),
      settings_(TrueSettings()),
      feed_(std::make_unique<PipelineFeed>(settings_)),
      truth_(feed_->model.NewWriter(NodeOrigin::kTruth)) {}

void SimulatorFeed::RunUntil(double until_s) {
  while (true) {
    const std::optional<DeviceSample> sample = source_.Next();
    if (!sample) return;
    const double now_s = sample->timestamp_s;
    // Every server of the device set: the video comes from the second.
    for (const ServePlan& plan : plans_) {
      for (const Message& m : plan.Messages(*sample, now_s)) feed_->Send(m, now_s);
    }
    for (const SequenceTransform& t : sample->truthTransforms) {
      if (t.name == scene::kTipTrueToTracker) truth_->SetTransform(t.name, Rigid3(t.matrix), now_s);
    }
    feed_->Tick(now_s);
    if (now_s >= until_s) return;
  }
}

}  // namespace emtrust::testing
