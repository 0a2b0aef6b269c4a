#include "Host/OnlineSession.h"

#include <atomic>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/HostClock.h"
#include "Host/MessageQueue.h"
#include "Host/RecordingThread.h"
#include "Host/SessionCommands.h"
#include "Host/SessionSinks.h"
#include "Host/SimulatorTruth.h"
#include "Host/StreamTable.h"
#include "Host/Upstream.h"
#include "IGTL/IgtlServer.h"
#include "IGTL/Remote/CommandService.h"
#include "IO/Config/CalibrationFile.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"
#include "Pipeline/TipSearch.h"
#include "Scene/SceneModel.h"
#include "Vision/VisionCorrection.h"

namespace emtrust {

std::string UpstreamSpec::Describe() const {
  if (kind == Kind::kIgtl) {
    std::string servers = host + ":" + std::to_string(port);
    for (const Server& more : moreServers) {
      servers += " + " + more.host + ":" + std::to_string(more.port);
    }
    return servers;
  }
  if (kind == Kind::kPushed) return "the host's nodes";
  return "simulator " + scenario + ", seed " + std::to_string(seed);
}

const char* ToString(LinkState state) {
  switch (state) {
    case LinkState::kIdle:
      return "idle";
    case LinkState::kConnecting:
      return "connecting";
    case LinkState::kConnected:
      return "connected";
  }
  return "idle";
}

namespace {

constexpr std::chrono::milliseconds kPoll{10};

// The calibration as the pipeline takes it, and what the vision-based correction needs beyond it.
struct Calibration {
  OnlineSettings settings;
  std::shared_ptr<VisionCorrector> vision;  // null without the camera or the tip axis
};

Calibration ReadSessionCalibration(const PlusConfiguration& configuration,
                                   const SessionOptions& options) {
  Calibration calibration;
  const std::string& source = configuration.sourceName();
  calibration.settings = ReadOnlineSettings(configuration, source);
  calibration.settings.staleLimit_s = options.staleLimit_s;
  calibration.settings.ultrasoundImageName = options.ultrasoundImageName;
  calibration.settings.videoImageName = options.videoImageName;
  ApplyUpstreamTiming(options.upstreamTiming, &calibration.settings);
  const EMTrustCalibration parts = ReadCalibration(configuration);
  if (calibration.settings.camera && parts.tipAxisBase_mm && parts.tipAxisDirection) {
    calibration.vision = std::make_shared<VisionCorrector>(
        *calibration.settings.camera, *parts.tipAxisBase_mm, *parts.tipAxisDirection);
  }
  return calibration;
}

PipelineTuning TuningOf(const OnlineSettings& settings) {
  PipelineTuning tuning;
  tuning.threshold = settings.distrust.threshold;
  tuning.rotationWeight_mmPerDeg = settings.distrust.rotationWeight_mmPerDeg;
  tuning.redundancyMethod = settings.distrust.redundancyMethod;
  tuning.staleLimit_s = settings.staleLimit_s;
  if (settings.tip) {
    tuning.tipThreshold_mm = settings.tip->threshold_mm;
    tuning.tipDistrustSetsState = settings.tip->source == DistrustSource::kTip;
    tuning.maxFusedSigma_mm = settings.tip->maxFusedSigma_mm;
  }
  return tuning;
}

OnlineSettings Tuned(OnlineSettings settings, const PipelineTuning& tuning) {
  settings.distrust.threshold = tuning.threshold;
  settings.distrust.rotationWeight_mmPerDeg = tuning.rotationWeight_mmPerDeg;
  settings.distrust.redundancyMethod = tuning.redundancyMethod;
  settings.staleLimit_s = tuning.staleLimit_s;
  if (settings.tip && tuning.hasTip()) {
    settings.tip->threshold_mm = tuning.tipThreshold_mm;
    settings.tip->maxFusedSigma_mm = tuning.maxFusedSigma_mm;
  }
  return settings;
}

}  // namespace

class OnlineSession::Impl {
 public:
  Impl(const PlusConfiguration& configuration, SceneModel* model, SessionOptions options)
      : options_(std::move(options)),
        calibration_(ReadSessionCalibration(configuration, options_)),
        tuning_(TuningOf(calibration_.settings)),
        sinks_(model, &truth_, [this](std::shared_ptr<const Bytes> message) { Send(message); }),
        model_(model) {
    if (model_) model_->SetCalibration(calibration_.settings);
    BuildPipeline();
  }

  ~Impl() {
    StopCommands();
    StopThreads();
    upstream_.reset();
    std::atomic_store(&recorder_, std::shared_ptr<RecordingThread>());
    StopServer();
  }

  void Connect(const UpstreamSpec& spec) {
    std::lock_guard<std::mutex> lock(control_);
    StopThreads();
    upstream_.reset();
    spec_.reset();
    streams_.Clear();
    std::atomic_store(&pushed_, std::shared_ptr<MessageQueue>());
    if (spec.kind == UpstreamSpec::Kind::kSimulator) {
      upstream_ = StartSimulator(spec, calibration_.settings.emTimeOffset_s, &truth_);
    } else if (spec.kind == UpstreamSpec::Kind::kPushed) {
      auto queue = std::make_shared<MessageQueue>(1024);
      upstream_ = PushedUpstream(queue);
      std::atomic_store(&pushed_, queue);
    } else {
      DecodeLimits limits;
      limits.maxBodyBytes = options_.maxBodyBytes;
      upstream_ = ConnectIgtl(spec, limits);
    }
    spec_ = spec;
    StartThreads();
  }

  bool PushUpstream(Message message) {
    const std::shared_ptr<MessageQueue> queue = std::atomic_load(&pushed_);
    return queue && queue->Push(std::move(message));
  }

  void Disconnect() {
    std::lock_guard<std::mutex> lock(control_);
    std::atomic_store(&pushed_, std::shared_ptr<MessageQueue>());
    StopThreads();
    upstream_.reset();
    spec_.reset();
  }

  void Listen(std::uint16_t port, const std::string& address,
              std::optional<std::uint16_t> videoPort) {
    StopCommands();
    std::lock_guard<std::mutex> lock(control_);
    StopServer();
    IgtlServerOptions server;
    server.address = address;
    server.port = port;
    server.limits.maxBodyBytes = options_.maxBodyBytes;
    auto started = std::make_shared<IgtlServer>(server);
    started->Start();
    if (videoPort) {
      server.port = *videoPort;
      auto video = std::make_shared<IgtlServer>(server);
      video->Start();
      std::atomic_store(&videoServer_, video);
    }
    listenAddress_ = address;
    std::atomic_store(&server_, started);
    sinks_.SetDownstream(true);
    commands_ =
        std::make_unique<CommandService>(*started, SessionCommands(RecordingControl()),
                                         [this](const std::string& line) { LogCommand(line); });
  }

  void StopListening() {
    StopCommands();
    std::lock_guard<std::mutex> lock(control_);
    StopServer();
  }

  void StartRecording(const std::string& path) {
    std::lock_guard<std::mutex> lock(control_);
    std::shared_ptr<RecordingThread> recorder;
    try {
      recorder = std::make_shared<RecordingThread>(path);
    } catch (const std::invalid_argument& error) {
      throw InputError(path, "", "a .igs.mha file to record to", error.what());
    }
    std::atomic_store(&recorder_, recorder);
  }

  std::vector<RecordedFile> StopRecording() {
    std::shared_ptr<RecordingThread> recorder;
    {
      std::lock_guard<std::mutex> lock(control_);
      recorder = std::atomic_exchange(&recorder_, std::shared_ptr<RecordingThread>());
    }
    // A pipeline thread may still hold it for a moment: what it hands over now is not recorded.
    return recorder ? recorder->Finish() : std::vector<RecordedFile>{};
  }

  void SetCalibration(const PlusConfiguration& configuration) {
    Calibration calibration = ReadSessionCalibration(configuration, options_);
    std::lock_guard<std::mutex> lock(control_);
    StopThreads();
    calibration_ = std::move(calibration);
    {
      std::lock_guard<std::mutex> tuningLock(tuningMutex_);
      const bool vision = tuning_.visionCorrection;
      tuning_ = TuningOf(calibration_.settings);
      tuning_.visionCorrection = vision;
      tuningChanged_ = false;
    }
    if (model_) model_->SetCalibration(calibration_.settings);
    BuildPipeline();
    if (upstream_) StartThreads();
  }

  void Apply(const PipelineTuning& tuning) {
    std::lock_guard<std::mutex> lock(tuningMutex_);
    tuning_ = tuning;
    tuningChanged_ = true;
    visionEnabled_ = tuning.visionCorrection;
  }

  PipelineTuning tuning() const {
    std::lock_guard<std::mutex> lock(tuningMutex_);
    return tuning_;
  }

  void SetTransformTap(std::shared_ptr<const TransformTap> tap) { std::atomic_store(&tap_, tap); }

  SessionStatus status() const {
    std::lock_guard<std::mutex> lock(control_);
    SessionStatus status;
    if (upstream_ && spec_) {
      const UpstreamStats link = upstream_->stats();
      status.upstream = link.state;
      status.upstreamDescription = spec_->Describe();
      status.connections = link.connections;
      status.lastError = link.lastError;
      status.decodeErrors = link.decodeErrors;
      status.droppedMessages = link.droppedMessages;
    }
    status.streams = streams_.Read(clock_.Now());
    if (const auto server = std::atomic_load(&server_)) {
      status.listening = true;
      status.listenAddress = listenAddress_;
      status.listenPort = server->port();
      const IgtlServerStats served = server->stats();
      status.downstreamClients = served.connectedClients;
      status.downstreamDropped = served.droppedMessages;
    }
    if (const auto video = std::atomic_load(&videoServer_)) {
      status.videoListenPort = video->port();
      status.downstreamDropped += video->stats().droppedMessages;
    }
    if (commands_) {
      const CommandServiceStats commands = commands_->stats();
      status.commandsAnswered = commands.answered;
      status.commandsFailed = commands.failed;
      status.commandsMalformed = commands.malformed;
    }
    {
      std::lock_guard<std::mutex> logLock(commandLogMutex_);
      status.commandLog.assign(commandLog_.begin(), commandLog_.end());
      status.commandLines = commandLines_;
    }
    if (const auto recorder = std::atomic_load(&recorder_)) {
      status.recording = true;
      status.recordPath = recorder->path();
      status.recordedMessages = recorder->recorded();
      status.recordDropped = recorder->dropped();
      status.recordSkipped = recorder->skipped();
      status.recordNotes = recorder->notes();
    }
    status.evaluatedSamples = pipeline_->evaluatedSamples();
    status.skippedMessages = pipeline_->skippedMessages();
    status.supersededImages = superseded_.load();
    std::lock_guard<std::mutex> errorLock(errorMutex_);
    status.pipelineErrors = errors_;
    status.lastPipelineError = lastError_;
    return status;
  }

 private:
  void BuildPipeline() {
    const OnlineSettings settings = Tuned(calibration_.settings, tuning());
    pipeline_ = std::make_unique<OnlinePipeline>(settings, sinks_.tracking(), sinks_.images());
    if (!calibration_.vision) return;
    pipeline_->SetVisionCorrection(
        [corrector = calibration_.vision, enabled = &visionEnabled_](const VisionFrame& frame) {
          std::optional<Rigid3> tip;
          if (!enabled->load() || !frame.latest->hasTip) return tip;
          // With a bending calibration, around the fused tip (TipSearch).
          const TipSearch search = TipSearchOf(*frame.latest, corrector->options().roiMargin_mm);
          if (!search.search) return tip;
          const VisionCorrectionResult& result =
              corrector->Correct(*frame.frame, frame.cameraToTracker,
                                 search.tipFromRaw * frame.latest->tipToTracker, search.margin_mm);
          if (result.corrected()) tip = result.tipVisionToTracker;
          return tip;
        });
  }

  void StartThreads() {
    stop_ = false;
    tracking_ = std::thread([this] { TrackingLoop(); });
    imaging_ = std::thread([this] { ImageLoop(); });
  }

  void StopThreads() {
    if (!tracking_.joinable()) return;
    stop_ = true;
    images_.Interrupt();
    tracking_.join();
    imaging_.join();
  }

  // What the remote control's StartRecording and StopRecording switch (on the service's thread).
  SessionRecordingControl RecordingControl() {
    SessionRecordingControl control;
    control.recording = [this] { return std::atomic_load(&recorder_) != nullptr; };
    control.start = [this](const std::string& path) { StartRecording(path); };
    control.stop = [this] { return StopRecording(); };
    return control;
  }

  void LogCommand(const std::string& line) {
    std::lock_guard<std::mutex> lock(commandLogMutex_);
    commandLog_.push_back(line);
    if (commandLog_.size() > kCommandLogLines) commandLog_.pop_front();
    ++commandLines_;
  }

  // Outside control_: the command under way may be starting or stopping a recording, which takes
  // it; the service finishes that command before it goes.
  void StopCommands() {
    std::unique_ptr<CommandService> commands;
    {
      std::lock_guard<std::mutex> lock(control_);
      commands = std::move(commands_);
    }
    commands.reset();
  }

  void StopServer() {
    sinks_.SetDownstream(false);
    if (const auto server = std::atomic_exchange(&server_, std::shared_ptr<IgtlServer>())) {
      server->Stop();
    }
    if (const auto video = std::atomic_exchange(&videoServer_, std::shared_ptr<IgtlServer>())) {
      video->Stop();
    }
  }

  void Send(std::shared_ptr<const Bytes> message) {
    if (const auto video = std::atomic_load(&videoServer_)) {
      if (IsOverlay(*message)) {
        video->Broadcast(std::move(message));
        return;
      }
    }
    if (const auto server = std::atomic_load(&server_)) server->Broadcast(std::move(message));
  }

  // Whether an encoded message is the Overlay image (its header's device name).
  static bool IsOverlay(const Bytes& message) {
    constexpr std::size_t kNameOffset = 2 + 12;
    constexpr std::size_t kNameBytes = 20;
    const std::string_view name = outputs::kOverlay;
    return message.size() >= kNameOffset + kNameBytes &&
           std::memcmp(message.data() + kNameOffset, name.data(), name.size()) == 0 &&
           (name.size() == kNameBytes || message[kNameOffset + name.size()] == 0);
  }

  // The tracking thread: every upstream message in order; the images the pipeline draws go on to
  // the image thread, everything else is done here and then recorded.
  void TrackingLoop() {
    while (!stop_) {
      std::optional<Message> message = upstream_->Pop(kPoll);
      // After the wait: a message taken off the queue once Apply() has returned sees its tuning.
      ApplyTuning();
      try {
        if (message) OnUpstream(std::move(*message), clock_.Now());
        pipeline_->Tick(clock_.Now());
      } catch (const std::exception& error) {
        CountError(error);
      }
    }
  }

  void OnUpstream(Message message, double now_s) {
    streams_.Count(message, now_s);
    if (const auto* image = std::get_if<ImageMessage>(&message)) {
      const OnlineSettings& settings = calibration_.settings;
      if (image->deviceName == settings.ultrasoundImageName ||
          image->deviceName == settings.videoImageName) {
        // Latest value: a frame of the same stream still waiting is superseded (and recorded).
        if (std::optional<Message> superseded = images_.PushReplacing(std::move(message))) {
          ++superseded_;
          if (const auto recorder = std::atomic_load(&recorder_)) {
            recorder->Record(std::move(*superseded));
          }
        }
        return;
      }
    }
    if (const auto* transform = std::get_if<TransformMessage>(&message)) {
      if (model_) {
        model_->SetUpstreamTransform(transform->deviceName, transform->transform,
                                     transform->timestamp_s);
      }
      if (const auto tap = std::atomic_load(&tap_)) (*tap)(*transform);
    }
    pipeline_->OnMessage(message, now_s);
    if (const auto recorder = std::atomic_load(&recorder_)) recorder->Record(std::move(message));
  }

  // The image thread: the newest frame of each stream (the queue keeps one per stream while the
  // last is drawn), in arrival order, then recorded.
  void ImageLoop() {
    std::vector<Message> batch;
    batch.reserve(8);
    while (!stop_) {
      batch.clear();
      if (images_.PopAll(&batch, kPoll) == 0) continue;
      const auto recorder = std::atomic_load(&recorder_);
      for (Message& image : batch) {
        try {
          pipeline_->OnMessage(image, clock_.Now());
        } catch (const std::exception& error) {
          CountError(error);
        }
        if (recorder) recorder->Record(std::move(image));
      }
    }
  }

  // A message the pipeline could not process is skipped and said, never the end of a thread.
  void CountError(const std::exception& error) {
    std::lock_guard<std::mutex> lock(errorMutex_);
    ++errors_;
    lastError_ = error.what();
  }

  void ApplyTuning() {
    if (!tuningChanged_.load()) return;
    PipelineTuning tuning;
    {
      std::lock_guard<std::mutex> lock(tuningMutex_);
      tuning = tuning_;
      tuningChanged_ = false;
    }
    pipeline_->Retune(tuning.threshold, tuning.rotationWeight_mmPerDeg, tuning.redundancyMethod,
                      tuning.staleLimit_s);
    if (tuning.hasTip()) pipeline_->RetuneTip(tuning.tipThreshold_mm, tuning.maxFusedSigma_mm);
  }

  const SessionOptions options_;
  Calibration calibration_;
  mutable std::mutex tuningMutex_;
  PipelineTuning tuning_;
  std::atomic<bool> tuningChanged_{false};
  std::atomic<bool> visionEnabled_{true};

  TruthBuffer truth_;
  SessionSinks sinks_;
  SceneModel* model_;
  HostClock clock_;

  mutable std::mutex control_;  // serialises the host's calls
  std::unique_ptr<OnlinePipeline> pipeline_;
  std::unique_ptr<Upstream> upstream_;
  std::optional<UpstreamSpec> spec_;
  std::string listenAddress_;
  std::shared_ptr<IgtlServer> server_;         // atomic_load/store: read by the pipeline
  std::shared_ptr<IgtlServer> videoServer_;    // atomic_load/store: the Overlay's, or null
  std::shared_ptr<RecordingThread> recorder_;  // atomic_load/store: read by the pipeline
  std::shared_ptr<const TransformTap> tap_;    // atomic_load/store: read by the tracking thread
  std::shared_ptr<MessageQueue> pushed_;       // atomic_load/store: kPushed's queue, or null
  std::unique_ptr<CommandService> commands_;   // with server_

  static constexpr std::size_t kCommandLogLines = 32;
  mutable std::mutex commandLogMutex_;
  std::deque<std::string> commandLog_;
  std::uint64_t commandLines_ = 0;

  StreamTable streams_;
  MessageQueue images_{8};  // at most one per stream (PushReplacing)
  std::atomic<std::uint64_t> superseded_{0};
  mutable std::mutex errorMutex_;
  std::uint64_t errors_ = 0;
  std::string lastError_;
  std::atomic<bool> stop_{false};
  std::thread tracking_;
  std::thread imaging_;
};

OnlineSession::OnlineSession(const PlusConfiguration& calibration, SceneModel* model,
                             SessionOptions options)
    : impl_(std::make_unique<Impl>(calibration, model, std::move(options))) {}

OnlineSession::~OnlineSession() = default;

void OnlineSession::Connect(const UpstreamSpec& upstream) { impl_->Connect(upstream); }
void OnlineSession::Disconnect() { impl_->Disconnect(); }
bool OnlineSession::PushUpstream(Message message) {
  return impl_->PushUpstream(std::move(message));
}
void OnlineSession::Listen(std::uint16_t port, const std::string& address,
                           std::optional<std::uint16_t> videoPort) {
  impl_->Listen(port, address, videoPort);
}
void OnlineSession::StopListening() { impl_->StopListening(); }
void OnlineSession::StartRecording(const std::string& path) { impl_->StartRecording(path); }
std::vector<RecordedFile> OnlineSession::StopRecording() { return impl_->StopRecording(); }
void OnlineSession::SetCalibration(const PlusConfiguration& calibration) {
  impl_->SetCalibration(calibration);
}
void OnlineSession::Apply(const PipelineTuning& tuning) { impl_->Apply(tuning); }
PipelineTuning OnlineSession::tuning() const { return impl_->tuning(); }
void OnlineSession::SetTransformTap(std::shared_ptr<const TransformTap> tap) {
  impl_->SetTransformTap(std::move(tap));
}
SessionStatus OnlineSession::status() const { return impl_->status(); }

}  // namespace emtrust
