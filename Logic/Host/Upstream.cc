#include "Host/Upstream.h"

#include <atomic>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/MessageQueue.h"
#include "Host/SimulatorCalibration.h"
#include "Host/SimulatorTruth.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/StreamClock.h"
#include "IGTL/Devices/Streamer.h"
#include "IGTL/IgtlClient.h"
#include "Scene/SceneModel.h"
#include "Simulation/Live/SimulatorSource.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust {

namespace {

class IgtlUpstream : public Upstream {
 public:
  explicit IgtlUpstream(IgtlClientOptions options) : client_(std::move(options)) {
    client_.Start();
  }
  ~IgtlUpstream() override { client_.Stop(); }

  std::optional<Message> Pop(std::chrono::milliseconds timeout) override {
    return client_.Pop(timeout);
  }
  UpstreamStats stats() const override {
    const IgtlClientStats client = client_.stats();
    UpstreamStats stats;
    stats.state = client.connected ? LinkState::kConnected : LinkState::kConnecting;
    stats.connections = client.connections;
    stats.droppedMessages = client.droppedMessages;
    stats.decodeErrors = client.decodeErrors;
    stats.lastError = client.lastError;
    return stats;
  }

 private:
  IgtlClient client_;
};

// The streamer of `emtrust devices` on a thread of its own, sending into a queue.
class SimulatorUpstream : public Upstream {
 public:
  SimulatorUpstream(const UpstreamSpec& spec, double emTimeOffset_s, TruthBuffer* truth)
      : config_(spec.config.empty() ? DefaultSimulatorConfig() : spec.config),
        server_(LoadPlusServerConfig(config_)),
        source_(world::ReadWorldConfig(PlusConfiguration::Load(config_)), spec.scenario, spec.seed,
                VideoOf(spec)),
        plan_(ServePlan::FromConfig(server_, source_, config_)),
        streamer_(
            source_, plan_, [this](const Message& message) { staged_.push_back(message); },
            clock_) {
    // A sample's messages are held back until its truth is known, so that the pipeline never
    // evaluates a sample whose truth is still to come.
    streamer_.SetSentSampleSink(
        [this, truth, emTimeOffset_s](const DeviceSample& sample, double sent_s) {
          for (const SequenceTransform& t : sample.truthTransforms) {
            if (!truth || t.name != scene::kTipTrueToTracker || t.status != TransformStatus::kOk) {
              continue;
            }
            truth->Add(sent_s + emTimeOffset_s, Rigid3(t.matrix));
          }
          for (Message& message : staged_) queue_.Push(std::move(message));
          staged_.clear();
        });
    thread_ = std::thread([this] { streamer_.Run(stop_); });
  }
  ~SimulatorUpstream() override {
    stop_ = true;
    thread_.join();
  }

  std::optional<Message> Pop(std::chrono::milliseconds timeout) override {
    return queue_.Pop(timeout);
  }
  UpstreamStats stats() const override {
    UpstreamStats stats;
    stats.state = LinkState::kConnected;
    stats.connections = 1;
    stats.droppedMessages = queue_.dropped();
    return stats;
  }

 private:
  static std::optional<world::VideoSize> VideoOf(const UpstreamSpec& spec) {
    if (spec.videoWidth_px <= 0 || spec.videoHeight_px <= 0) return std::nullopt;
    return world::VideoSize{spec.videoWidth_px, spec.videoHeight_px};
  }

  std::string config_;
  PlusServerConfig server_;
  world::SimulatorSource source_;
  ServePlan plan_;
  SystemStreamClock clock_;
  MessageQueue queue_{1024};
  std::vector<Message> staged_;  // the messages of the sample being sent
  Streamer streamer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class QueueUpstream : public Upstream {
 public:
  explicit QueueUpstream(std::shared_ptr<MessageQueue> queue) : queue_(std::move(queue)) {}
  std::optional<Message> Pop(std::chrono::milliseconds timeout) override {
    return queue_->Pop(timeout);
  }
  UpstreamStats stats() const override {
    UpstreamStats stats;
    stats.state = LinkState::kConnected;
    stats.connections = 1;
    stats.droppedMessages = queue_->dropped();
    return stats;
  }

 private:
  std::shared_ptr<MessageQueue> queue_;
};

}  // namespace

std::unique_ptr<Upstream> PushedUpstream(std::shared_ptr<MessageQueue> queue) {
  return std::make_unique<QueueUpstream>(std::move(queue));
}

std::unique_ptr<Upstream> ConnectIgtl(const UpstreamSpec& spec, const DecodeLimits& limits) {
  IgtlClientOptions options;
  options.host = spec.host;
  options.port = spec.port;
  options.limits = limits;
  options.maxRetryDelay = std::chrono::milliseconds(200);
  return std::make_unique<IgtlUpstream>(std::move(options));
}

std::unique_ptr<Upstream> StartSimulator(const UpstreamSpec& spec, double emTimeOffset_s,
                                         TruthBuffer* truth) {
  return std::make_unique<SimulatorUpstream>(spec, emTimeOffset_s, truth);
}

}  // namespace emtrust
