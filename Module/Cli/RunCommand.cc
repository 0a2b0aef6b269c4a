// emtrust run --upstream HOST:PORT --listen PORT --calibration CALIB.xml [--record FILE]
//             [--address A]: the online bridge (ARCHITECTURE §2, §4). A receive thread (IgtlClient)
// decodes the upstream server's messages into a queue; this thread pumps them through the
// online pipeline and serves the results on its own OpenIGTLink server.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "HostPort.h"
#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/PlusConfiguration.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/MessageRecorder.h"
#include "Pipeline/OnlinePipeline.h"
#include "StopSignal.h"
#include "Vision/VisionCorrection.h"

namespace emtrust::cli {
namespace {

struct RunArguments {
  std::string upstream;
  int listen = kDefaultIgtlPort;
  std::string calibration;
  std::string record;
  std::string address = "127.0.0.1";
  double staleLimit_s = 0.25;
  std::string ultrasoundName = OnlineSettings{}.ultrasoundImageName;
  std::string videoName = OnlineSettings{}.videoImageName;
  std::uint64_t maxBodyBytes = 64u << 20;
};

// Seconds on the epoch scale, as PLUS stamps its messages, but steady: staleness must not jump
// when the wall clock is set.
class HostClock {
 public:
  HostClock()
      : start_(std::chrono::steady_clock::now()),
        epoch_s_(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                     .count()) {}
  double Now() const {
    return epoch_s_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double epoch_s_;
};

// Says on standard error what changed upstream and downstream since the last call: connection
// state, messages dropped from full queues, undecodable input.
class LinkReport {
 public:
  void Update(const IgtlClientStats& up, const IgtlServerStats& down) {
    if (up.connected != last_.connected) {
      std::fprintf(stderr, "emtrust run: upstream %s\n",
                   up.connected ? "connected" : ("lost (" + up.lastError + ")").c_str());
    }
    if (up.droppedMessages > last_.droppedMessages) {
      std::fprintf(stderr, "emtrust run: %llu upstream messages dropped (processing behind)\n",
                   static_cast<unsigned long long>(up.droppedMessages - last_.droppedMessages));
    }
    if (up.decodeErrors > last_.decodeErrors) {
      std::fprintf(stderr, "emtrust run: %llu upstream messages skipped; last: %s\n",
                   static_cast<unsigned long long>(up.decodeErrors - last_.decodeErrors),
                   up.lastError.c_str());
    }
    if (down.droppedMessages > lastDropped_) {
      std::fprintf(stderr, "emtrust run: %llu messages dropped for slow downstream clients\n",
                   static_cast<unsigned long long>(down.droppedMessages - lastDropped_));
    }
    last_ = up;
    lastDropped_ = down.droppedMessages;
  }

 private:
  IgtlClientStats last_;
  std::uint64_t lastDropped_ = 0;
};

OnlineSettings Settings(const RunArguments& arguments) {
  OnlineSettings settings =
      ReadOnlineSettings(PlusConfiguration::Load(arguments.calibration), arguments.calibration);
  settings.staleLimit_s = arguments.staleLimit_s;
  settings.ultrasoundImageName = arguments.ultrasoundName;
  settings.videoImageName = arguments.videoName;
  return settings;
}

// The paper's vision-based correction as the pipeline's hook, when the calibration has what it
// needs (the tip axis and the camera): run on the frames that arrive while the tip is DISTORTED.
void PlugVisionCorrection(const RunArguments& arguments, const OnlineSettings& settings,
                          OnlinePipeline* pipeline) {
  const EMTrustCalibration calibration =
      ReadCalibration(PlusConfiguration::Load(arguments.calibration));
  if (!settings.camera || !calibration.tipAxisBase_mm || !calibration.tipAxisDirection) {
    std::fprintf(stderr, "emtrust run: no vision-based correction (the calibration lacks the %s)\n",
                 settings.camera ? "tip axis" : "camera");
    return;
  }
  auto corrector = std::make_shared<VisionCorrector>(*settings.camera, *calibration.tipAxisBase_mm,
                                                     *calibration.tipAxisDirection);
  pipeline->SetVisionCorrection([corrector](const VisionFrame& frame) -> std::optional<Rigid3> {
    if (!frame.latest->hasTip) return std::nullopt;
    const VisionCorrectionResult& result =
        corrector->Correct(*frame.frame, frame.cameraToTracker, frame.latest->tipToTracker);
    if (!result.corrected()) return std::nullopt;
    return result.tipVisionToTracker;
  });
}

void Run(const RunArguments& arguments) {
  IgtlClientOptions upstream;
  ParseHostPort(arguments.upstream, "--upstream", &upstream);
  upstream.limits.maxBodyBytes = arguments.maxBodyBytes;
  // Short retries: the state must recover within a second of the upstream server's return.
  upstream.maxRetryDelay = std::chrono::milliseconds(200);
  IgtlServerOptions downstream;
  downstream.address = arguments.address;
  downstream.port = static_cast<std::uint16_t>(arguments.listen);
  downstream.limits.maxBodyBytes = arguments.maxBodyBytes;
  IgtlServer server(downstream);
  IgtlSceneSink sink(
      [&server](std::shared_ptr<const Bytes> message) { server.Broadcast(std::move(message)); });
  const OnlineSettings settings = Settings(arguments);
  OnlinePipeline pipeline(settings, &sink);
  PlugVisionCorrection(arguments, settings, &pipeline);
  std::unique_ptr<MessageRecorder> recorder;
  if (!arguments.record.empty()) recorder = std::make_unique<MessageRecorder>(arguments.record);

  InstallStopHandlers();
  server.Start();
  std::fprintf(stderr, "emtrust run: listening on %s:%u, upstream %s:%u\n",
               downstream.address.c_str(), unsigned(server.port()), upstream.host.c_str(),
               unsigned(upstream.port));
  IgtlClient client(upstream);
  client.Start();
  const HostClock clock;
  LinkReport report;
  double nextReport_s = clock.Now();
  while (!stopRequested) {
    if (std::optional<Message> message = client.Pop(std::chrono::milliseconds(10))) {
      if (recorder) recorder->Record(*message);
      pipeline.OnMessage(*message, clock.Now());
    }
    const double now_s = clock.Now();
    pipeline.Tick(now_s);
    if (now_s < nextReport_s) continue;
    nextReport_s = now_s + 0.5;
    report.Update(client.stats(), server.stats());
    if (recorder) recorder->Flush();
  }
  client.Stop();
  if (recorder) recorder->Close();
  server.Stop();
  std::fprintf(stderr,
               "emtrust run: stopped after %llu EM samples, %llu messages skipped; %llu "
               "messages recorded\n",
               static_cast<unsigned long long>(pipeline.evaluatedSamples()),
               static_cast<unsigned long long>(pipeline.skippedMessages()),
               static_cast<unsigned long long>(recorder ? recorder->recorded() : 0));
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto arguments = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Online error detection: connects to an OpenIGTLink device server (PlusServer or "
      "`emtrust devices`), evaluates every EM sample and serves ShaftToTracker, TipToTracker, "
      "TipRedundToTracker, ImageToTracker, the Ultrasound and Overlay images and the "
      "EMTrustStatus string on its own OpenIGTLink server. Stops on Ctrl-C or SIGTERM.");
  run->add_option("--upstream", arguments->upstream, "Device server to connect to, HOST:PORT")
      ->required();
  run->add_option("--listen", arguments->listen, "Port of our server; 0 lets the system choose")
      ->required()
      ->check(CLI::Range(0, 65535));
  run->add_option("--calibration", arguments->calibration,
                  "PLUS configuration with EMTrust's calibration and device time offsets")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--record", arguments->record,
                  "Record every received message to this .igs.mha while running (images of "
                  "each device beside it)");
  run->add_option("--address", arguments->address, "Address our server listens on")
      ->capture_default_str();
  run->add_option("--stale-limit", arguments->staleLimit_s,
                  "Seconds of silence of a needed stream after which the state is UNKNOWN")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  run->add_option("--ultrasound-name", arguments->ultrasoundName, "Upstream B-scan IMAGE name")
      ->capture_default_str();
  run->add_option("--video-name", arguments->videoName, "Upstream laparoscope IMAGE name")
      ->capture_default_str();
  run->add_option("--max-body-bytes", arguments->maxBodyBytes,
                  "Largest message body accepted from either side; larger ones close the "
                  "connection")
      ->capture_default_str();
  run->callback([arguments] { Run(*arguments); });
}

}  // namespace emtrust::cli
