// emtrust run --upstream HOST:PORT [--upstream HOST:PORT ...] --listen PORT --calibration CALIB.xml
//             [--record FILE]
//             [--address A] [--upstream-timing raw|corrected] [--upstream-config FILE]:
// the online bridge (ARCHITECTURE §2, §4), the host session without a
// scene: a receive thread decodes the upstream server's messages, the pipeline's tracking and
// image threads evaluate them, and its own OpenIGTLink server serves the results.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "Host/OnlineSession.h"
#include "IGTL/HostPort.h"
#include "IGTL/IgtlClient.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/PlusConfiguration.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/UpstreamTiming.h"
#include "StopSignal.h"

namespace emtrust::cli {
namespace {

struct RunArguments {
  std::vector<std::string> upstream;  // the device set's servers: tracking first, then video
  std::vector<int> listen;  // the results, then (optionally) the Overlay on a port of its own
  std::string calibration;
  std::string record;
  std::string address = "127.0.0.1";
  double staleLimit_s = 0.25;
  std::string ultrasoundName = OnlineSettings{}.ultrasoundImageName;
  std::string videoName = OnlineSettings{}.videoImageName;
  std::uint64_t maxBodyBytes = 64u << 20;
  std::string upstreamTiming;  // empty: what --upstream-config says, else raw
  std::string upstreamConfig;
};

// Says on standard error what changed upstream and downstream since the last call: connection
// state, messages dropped from full queues, undecodable input.
class LinkReport {
 public:
  void Update(const SessionStatus& now) {
    const bool connected = now.upstream == LinkState::kConnected;
    if (connected != connected_) {
      std::fprintf(stderr, "emtrust run: upstream %s\n",
                   connected ? "connected" : ("lost (" + now.lastError + ")").c_str());
    }
    Grown(now.droppedMessages, last_.droppedMessages,
          "upstream messages dropped (processing behind)");
    Grown(now.decodeErrors, last_.decodeErrors, "upstream messages skipped", now.lastError);
    Grown(now.downstreamDropped, last_.downstreamDropped,
          "messages dropped for slow downstream clients");
    Grown(now.recordDropped, last_.recordDropped, "messages not recorded (the disk is behind)");
    Grown(now.recordSkipped, last_.recordSkipped, "messages not recorded (no file can hold them)");
    for (std::size_t i = last_.recordNotes.size(); i < now.recordNotes.size(); ++i) {
      std::fprintf(stderr, "emtrust run: %s\n", now.recordNotes[i].c_str());
    }
    Grown(now.pipelineErrors, last_.pipelineErrors, "messages skipped in processing",
          now.lastPipelineError);
    // The remote-control commands answered since: the log keeps the latest lines only.
    const std::uint64_t unprinted = now.commandLines - last_.commandLines;
    const std::size_t first =
        now.commandLog.size() - std::min<std::uint64_t>(unprinted, now.commandLog.size());
    for (std::size_t i = first; i < now.commandLog.size(); ++i) {
      std::fprintf(stderr, "emtrust run: remote control: %s\n", now.commandLog[i].c_str());
    }
    connected_ = connected;
    last_ = now;
  }

 private:
  // "emtrust run: N WHAT[; last: WHY]" when a counter grew since the last report.
  static void Grown(std::uint64_t now, std::uint64_t before, const char* what,
                    const std::string& why = "") {
    if (now <= before) return;
    std::fprintf(stderr, "emtrust run: %llu %s%s%s\n",
                 static_cast<unsigned long long>(now - before), what,
                 why.empty() ? "" : "; last: ", why.c_str());
  }

  bool connected_ = false;
  SessionStatus last_;
};

// Says whether the paper's vision-based correction runs: it needs the tip axis and the camera.
void ReportVisionCorrection(const PlusConfiguration& calibration) {
  const EMTrustCalibration parts = ReadCalibration(calibration);
  if (parts.camera && parts.tipAxisBase_mm && parts.tipAxisDirection) return;
  std::fprintf(stderr, "emtrust run: no vision-based correction (the calibration lacks the %s)\n",
               parts.camera ? "tip axis" : "camera");
}

// Who applies the device time offsets, said on standard error with each device's offset.
UpstreamTiming SettleUpstreamTiming(const RunArguments& arguments,
                                    const PlusConfiguration& calibration) {
  std::optional<PlusConfiguration> deviceSet;
  if (!arguments.upstreamConfig.empty()) {
    deviceSet = PlusConfiguration::Load(arguments.upstreamConfig);
  }
  const TimingDecision decision =
      DecideUpstreamTiming(calibration, ParseUpstreamTiming(arguments.upstreamTiming),
                           deviceSet ? &*deviceSet : nullptr);
  for (const std::string& line : decision.warnings) {
    std::fprintf(stderr, "emtrust run: %s\n", line.c_str());
  }
  for (const std::string& line : decision.offsets) {
    std::fprintf(stderr, "emtrust run: %s\n", line.c_str());
  }
  return decision.timing;
}

void Run(const RunArguments& arguments) {
  UpstreamSpec upstream;
  upstream.kind = UpstreamSpec::Kind::kIgtl;
  for (std::size_t i = 0; i < arguments.upstream.size(); ++i) {
    IgtlClientOptions parsed;
    ParseHostPort(arguments.upstream[i], "--upstream", &parsed);
    if (i == 0) {
      upstream.host = parsed.host;
      upstream.port = parsed.port;
    } else {
      upstream.moreServers.push_back({parsed.host, parsed.port});
    }
  }
  SessionOptions options;
  options.staleLimit_s = arguments.staleLimit_s;
  options.ultrasoundImageName = arguments.ultrasoundName;
  options.videoImageName = arguments.videoName;
  options.maxBodyBytes = arguments.maxBodyBytes;
  const PlusConfiguration calibration = PlusConfiguration::Load(arguments.calibration);
  options.upstreamTiming = SettleUpstreamTiming(arguments, calibration);
  OnlineSession session(calibration, nullptr, options);
  ReportVisionCorrection(calibration);
  if (!arguments.record.empty()) session.StartRecording(arguments.record);

  InstallStopHandlers();
  if (arguments.listen.size() > 2) {
    throw InputError("--listen", "", "one port, or two (the results, then the Overlay)",
                     std::to_string(arguments.listen.size()) + " ports");
  }
  std::optional<std::uint16_t> videoPort;
  if (arguments.listen.size() > 1) videoPort = static_cast<std::uint16_t>(arguments.listen[1]);
  session.Listen(static_cast<std::uint16_t>(arguments.listen.front()), arguments.address,
                 videoPort);
  const SessionStatus listening = session.status();
  std::fprintf(stderr, "emtrust run: listening on %s:%u, upstream %s\n", arguments.address.c_str(),
               unsigned(listening.listenPort), upstream.Describe().c_str());
  if (videoPort) {
    std::fprintf(stderr, "emtrust run: listening on %s:%u for the Overlay\n",
                 arguments.address.c_str(), unsigned(listening.videoListenPort));
  }
  session.Connect(upstream);
  LinkReport report;
  while (!stopRequested) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    report.Update(session.status());
  }
  const SessionStatus last = session.status();
  session.Disconnect();
  session.StopListening();
  for (const RecordedFile& file : session.StopRecording()) {
    std::fprintf(stderr, "emtrust run: recorded %zu frames to %s\n", file.frames,
                 file.path.c_str());
  }
  std::fprintf(stderr,
               "emtrust run: stopped after %llu EM samples, %llu messages skipped; %llu "
               "messages recorded\n",
               static_cast<unsigned long long>(last.evaluatedSamples),
               static_cast<unsigned long long>(last.skippedMessages),
               static_cast<unsigned long long>(last.recordedMessages));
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
  run->add_option("--upstream", arguments->upstream,
                  "Device server to connect to, HOST:PORT; once per server of the device set "
                  "(PlusServer serves the laparoscope's video on a port of its own: the "
                  "simulator's set on 18944 and 18945), their messages merged")
      ->required()
      ->take_all();
  run->add_option("--listen", arguments->listen,
                  "Port of our server; 0 lets the system choose. Given twice, the Overlay video "
                  "goes out on the second port, apart from the results (as the device set serves "
                  "the laparoscope's video apart)")
      ->required()
      ->take_all()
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
  run->add_option("--upstream-timing", arguments->upstreamTiming,
                  "raw: the upstream sends its devices' own time (emtrust devices, a PlusServer "
                  "without LocalTimeOffsetSec) and the calibration's device time offsets are "
                  "added here; corrected: the upstream applied its offsets already (a PlusServer "
                  "whose device set has them) and none are added. Default: what "
                  "--upstream-config says, else raw")
      ->check(CLI::IsMember({"raw", "corrected"}));
  run->add_option("--upstream-config", arguments->upstreamConfig,
                  "The upstream PlusServer's device-set file: its timestamps are corrected when "
                  "its devices carry a non-zero LocalTimeOffsetSec")
      ->check(CLI::ExistingFile);
  run->add_option("--max-body-bytes", arguments->maxBodyBytes,
                  "Largest message body accepted from either side; larger ones close the "
                  "connection")
      ->capture_default_str();
  run->callback([arguments] { Run(*arguments); });
}

}  // namespace emtrust::cli
