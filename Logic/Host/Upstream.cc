#include "Host/Upstream.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/MessageQueue.h"
#include "Host/SimulatorCalibration.h"
#include "Host/SimulatorTruth.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/ServePlanSlot.h"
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

// One client per server of the device set, read as one upstream: a message is popped as soon as
// any client has one, the clients taken in turn, so that the tracking's connection never waits
// behind the video's. Each client keeps its messages' order.
class MergedIgtlUpstream : public Upstream {
 public:
  explicit MergedIgtlUpstream(std::vector<IgtlClientOptions> servers) {
    for (IgtlClientOptions& options : servers) {
      described_.push_back(options.host + ":" + std::to_string(options.port));
      options.onQueued = [this] { Ring(); };
      clients_.push_back(std::make_unique<IgtlClient>(std::move(options)));
    }
    for (const auto& client : clients_) client->Start();
  }
  ~MergedIgtlUpstream() override {
    for (const auto& client : clients_) client->Stop();
  }

  std::optional<Message> Pop(std::chrono::milliseconds timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      std::uint64_t seen = 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        seen = rings_;
      }
      for (std::size_t k = 0; k < clients_.size(); ++k) {
        const std::size_t i = (next_ + k) % clients_.size();
        if (std::optional<Message> message = clients_[i]->Pop(std::chrono::milliseconds(0))) {
          next_ = (i + 1) % clients_.size();
          return message;
        }
      }
      std::unique_lock<std::mutex> lock(mutex_);
      if (!rung_.wait_until(lock, deadline, [&] { return rings_ != seen; })) return std::nullopt;
    }
  }

  UpstreamStats stats() const override {
    UpstreamStats merged;
    bool all = true;
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      const IgtlClientStats client = clients_[i]->stats();
      all = all && client.connected;
      merged.connections += client.connections;
      merged.droppedMessages += client.droppedMessages;
      merged.decodeErrors += client.decodeErrors;
      if (merged.lastError.empty() && !client.lastError.empty() && !client.connected) {
        merged.lastError = described_[i] + ": " + client.lastError;
      }
    }
    merged.state = all ? LinkState::kConnected : LinkState::kConnecting;
    return merged;
  }

 private:
  void Ring() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++rings_;
    }
    rung_.notify_one();
  }

  std::mutex mutex_;
  std::condition_variable rung_;
  std::uint64_t rings_ = 0;  // messages queued by any client
  std::size_t next_ = 0;     // the client to look at first (only the popping thread)
  std::vector<std::string> described_;
  std::vector<std::unique_ptr<IgtlClient>> clients_;
};

// The streamer of `emtrust devices` on threads of its own (a lane per device), sending what
// every PlusOpenIGTLinkServer of the device set would serve into one queue.
class SimulatorUpstream : public Upstream {
 public:
  SimulatorUpstream(const UpstreamSpec& spec, double emTimeOffset_s, TruthBuffer* truth)
      : config_(spec.config.empty() ? DefaultSimulatorConfig() : spec.config),
        source_(world::ReadWorldConfig(PlusConfiguration::Load(config_)), spec.scenario, spec.seed,
                VideoOf(spec)),
        plans_(PlansOf(LoadPlusServerConfigs(config_), source_, config_)),
        streamer_(source_, OutputsOf(plans_, queue_), clock_) {
    // A sample's truth is known before its messages are queued, so that the pipeline never
    // evaluates a sample whose truth is still to come.
    streamer_.SetDueSampleSink([truth, emTimeOffset_s](const DeviceSample& sample, double sent_s) {
      for (const SequenceTransform& t : sample.truthTransforms) {
        if (!truth || t.name != scene::kTipTrueToTracker || t.status != TransformStatus::kOk) {
          continue;
        }
        truth->Add(sent_s + emTimeOffset_s, Rigid3(t.matrix));
      }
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

  static std::vector<std::unique_ptr<ServePlanSlot>> PlansOf(
      const std::vector<PlusServerConfig>& servers, const DeviceSource& source,
      const std::string& config) {
    std::vector<std::unique_ptr<ServePlanSlot>> plans;
    for (const PlusServerConfig& server : servers) {
      plans.push_back(
          std::make_unique<ServePlanSlot>(ServePlan::FromConfig(server, source, config)));
    }
    return plans;
  }
  static std::vector<StreamOutput> OutputsOf(
      const std::vector<std::unique_ptr<ServePlanSlot>>& plans, MessageQueue& queue) {
    std::vector<StreamOutput> outputs;
    for (const auto& plan : plans) {
      outputs.push_back({plan.get(), [&queue](const Message& message) { queue.Push(message); }});
    }
    return outputs;
  }

  std::string config_;
  world::SimulatorSource source_;
  std::vector<std::unique_ptr<ServePlanSlot>> plans_;
  SystemStreamClock clock_;
  MessageQueue queue_{1024};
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
  auto optionsOf = [&limits](const std::string& host, std::uint16_t port) {
    IgtlClientOptions options;
    options.host = host;
    options.port = port;
    options.limits = limits;
    options.maxRetryDelay = std::chrono::milliseconds(200);
    return options;
  };
  if (spec.moreServers.empty()) {
    return std::make_unique<IgtlUpstream>(optionsOf(spec.host, spec.port));
  }
  std::vector<IgtlClientOptions> servers{optionsOf(spec.host, spec.port)};
  for (const UpstreamSpec::Server& more : spec.moreServers) {
    servers.push_back(optionsOf(more.host, more.port));
  }
  return std::make_unique<MergedIgtlUpstream>(std::move(servers));
}

std::unique_ptr<Upstream> StartSimulator(const UpstreamSpec& spec, double emTimeOffset_s,
                                         TruthBuffer* truth) {
  return std::make_unique<SimulatorUpstream>(spec, emTimeOffset_s, truth);
}

}  // namespace emtrust
