#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/RedundancyCorrection.h"
#include "IGTL/Messages.h"
#include "IO/Config/PlusConfiguration.h"
#include "IO/Sequence/SequenceAppender.h"
#include "Pipeline/UpstreamTiming.h"

namespace emtrust {

class SceneModel;
class HandEyeCapture;

// Where the session's messages come from.
struct UpstreamSpec {
  // kPushed: the host hands the messages over itself (OnlineSession::PushUpstream), e.g. from
  // the transform and volume nodes that Slicer's OpenIGTLinkIF fills (Logic/MRML).
  enum class Kind { kIgtl, kSimulator, kPushed };
  Kind kind = Kind::kIgtl;
  // kIgtl: a PlusServer or `emtrust devices`, and the other servers of its device set, if any
  // (the laparoscope's video on a port of its own, PlusConfig/): a connection to each, their
  // messages merged as they arrive, each keeping its device's timestamps.
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultIgtlPort;
  struct Server {
    std::string host;
    std::uint16_t port = kDefaultIgtlPort;
  };
  std::vector<Server> moreServers;
  // kSimulator: the built-in simulator in this process (no socket), as `emtrust devices` serves
  // it; `config` is its device-set file (the project's simulator set when empty).
  std::string scenario = "paper-protocol";
  std::uint64_t seed = 1;
  std::string config;
  int videoWidth_px = 0;  // 0: the device set's size
  int videoHeight_px = 0;

  // "127.0.0.1:18944", "127.0.0.1:18944 + 127.0.0.1:18945" or "simulator paper-protocol, seed 1"
  std::string Describe() const;
};

// What of the pipeline a user may change while it runs (the settings panel). Applied between
// two messages: the next EM sample is evaluated with it.
struct PipelineTuning {
  double threshold = 0.0;  // δ_thresh, mm + weight · deg
  double rotationWeight_mmPerDeg = 3.0;
  RedundancyMethod redundancyMethod = RedundancyMethod::kPaper;
  double staleLimit_s = 0.25;
  bool visionCorrection = true;  // used only when the calibration has the tip axis and camera
  // With a bending calibration (NaN threshold without one): the threshold on TipDistrust_mm,
  // whether it sets the state (DistrustSource Tip) and the fused tip's σ limit.
  double tipThreshold_mm = std::numeric_limits<double>::quiet_NaN();
  bool tipDistrustSetsState = false;
  double maxFusedSigma_mm = 2.0;
  bool hasTip() const { return std::isfinite(tipThreshold_mm); }
};

// How a session reads its upstream, as `emtrust run`'s options set it.
struct SessionOptions {
  // Upstream IMAGE device names of the B-scan and the laparoscope video (OnlineSettings).
  std::string ultrasoundImageName = "Image_Image";
  std::string videoImageName = "Video_Video";
  double staleLimit_s = 0.25;
  std::uint64_t maxBodyBytes = 64u << 20;  // larger messages close the connection, either side
  // Whether the upstream's timestamps still need the calibration's device time offsets
  // (`emtrust run --upstream-timing`): raw for `emtrust devices` and the simulator, corrected
  // for a PlusServer whose device set applies them.
  UpstreamTiming upstreamTiming = UpstreamTiming::kRaw;
};

enum class LinkState { kIdle, kConnecting, kConnected };
const char* ToString(LinkState state);  // "idle", "connecting", "connected"

// One upstream stream (device name), as the connection panel lists it.
struct StreamStatus {
  std::string name;  // "ShaftToEmTracker", "Image_Image", ...
  std::string type;  // "TRANSFORM", "IMAGE", "STRING", "STATUS"
  std::uint64_t messages = 0;
  double rate_Hz = 0.0;  // over the last second
  double age_s = 0.0;    // since the last message, by the host's clock
};

struct SessionStatus {
  LinkState upstream = LinkState::kIdle;
  std::string upstreamDescription;  // UpstreamSpec::Describe(), empty when idle
  std::uint64_t connections = 0;    // successful connects, the first included
  std::string lastError;            // of the upstream link, as the client words it
  std::uint64_t decodeErrors = 0;   // upstream messages that could not be decoded, skipped
  std::vector<StreamStatus> streams;

  bool listening = false;  // the downstream server of `emtrust run`
  std::string listenAddress;
  std::uint16_t listenPort = 0;
  std::uint16_t videoListenPort = 0;  // the Overlay's server of its own, 0 without one
  std::size_t downstreamClients = 0;
  std::uint64_t downstreamDropped = 0;  // messages dropped for slow downstream clients

  // PLUS remote-control commands the downstream server answered (Host/SessionCommands.h), of
  // them failed, and those skipped as malformed; the latest log lines, oldest first, and how many
  // lines there were in all (a host prints those it has not printed yet).
  std::uint64_t commandsAnswered = 0;
  std::uint64_t commandsFailed = 0;
  std::uint64_t commandsMalformed = 0;
  std::vector<std::string> commandLog;  // at most the last 32
  std::uint64_t commandLines = 0;

  bool recording = false;
  std::string recordPath;
  std::uint64_t recordedMessages = 0;
  std::uint64_t recordSkipped = 0;  // messages no file could hold (a non-finite timestamp, …)
  std::vector<std::string> recordNotes;  // new image files for changes of geometry, in order

  std::uint64_t evaluatedSamples = 0;
  std::uint64_t skippedMessages = 0;   // out of order, bad images
  std::uint64_t droppedMessages = 0;   // pushed out of the upstream queue (processing behind)
  std::uint64_t supersededImages = 0;  // images replaced by a newer one before they were drawn
  std::uint64_t recordDropped = 0;     // messages the recording could not keep up with
  // Messages whose processing failed (skipped, the pipeline going on), and the last reason.
  std::uint64_t pipelineErrors = 0;
  std::string lastPipelineError;
};

// What every host runs (ARCHITECTURE §2, Logic/Host): the upstream link (an OpenIGTLink client,
// or the simulator in this process), the online pipeline on two threads — tracking, and images
// (B-scans, the overlay, the vision-based correction) — so that no video frame ever delays an EM
// sample, and optionally the downstream OpenIGTLink server and a recording. Results go to the
// scene model (a host's) and to the downstream server; the host's own thread only reads the
// model and calls the methods below, none of which waits on the pipeline for more than a copy.
// Thread-safe; every method may be called from any one host thread.
class OnlineSession {
 public:
  // `calibration`: a PLUS configuration with EMTrust's calibration (X, Y and threshold at least;
  // ImageToTip, the camera and the tip axis for the overlay and the vision-based correction),
  // and the devices' LocalTimeOffsetSec (added unless SessionOptions::upstreamTiming says the
  // upstream did). `model` may be null (`emtrust run`); it must outlive
  // the session. Throws InputError naming the configuration's source for what is missing.
  OnlineSession(const PlusConfiguration& calibration, SceneModel* model,
                SessionOptions options = {});
  ~OnlineSession();  // stops everything it started
  OnlineSession(const OnlineSession&) = delete;
  OnlineSession& operator=(const OnlineSession&) = delete;

  // Replaces the current upstream (if any) and starts the pipeline threads. Throws InputError for
  // an unknown scenario or an unreadable simulator configuration.
  void Connect(const UpstreamSpec& upstream);
  void Disconnect();
  // With a kPushed upstream: one message as a device server would have sent it. Returns false
  // when there is no such upstream, or its queue was full and dropped the oldest. Never waits.
  bool PushUpstream(Message message);

  // The downstream server, as `emtrust run --listen` serves it. Port 0: any free port (see
  // status().listenPort). Throws std::runtime_error when the address cannot be bound. Its
  // clients may also drive the session as a PlusServer, with PLUS's remote-control commands
  // (Host/SessionCommands.h: the device and channel ids, StartRecording / StopRecording).
  // With `videoPort`, the Overlay goes out on a second server of its own (as the device set serves
  // the laparoscope's video apart; 0: any free port, see status().videoListenPort), so that no
  // result waits on the wire behind a frame of it; without it on the first, with the rest.
  void Listen(std::uint16_t port, const std::string& address = "127.0.0.1",
              std::optional<std::uint16_t> videoPort = std::nullopt);
  void StopListening();

  // Records every received message as `emtrust run --record` does. Throws InputError for a path
  // that is not .igs.mha.
  void StartRecording(const std::string& path);
  // Records what was handed over and closes the files: them and their frames, the tracking file
  // first (none when there was no recording).
  std::vector<RecordedFile> StopRecording();

  // Replaces the calibration (a file loaded while running); the pipeline starts over with it,
  // keeping the upstream link. Throws InputError as the constructor does, keeping the old one.
  void SetCalibration(const PlusConfiguration& calibration);

  void Apply(const PipelineTuning& tuning);
  PipelineTuning tuning() const;

  // Every received TRANSFORM also goes to `tap`, on the tracking thread, before the pipeline
  // sees it (null: none). A tap must be quick and must not block.
  using TransformTap = std::function<void(const TransformMessage&)>;
  void SetTransformTap(std::shared_ptr<const TransformTap> tap);
  // Guided hand-eye capture from the live streams (a tap): while set, every received
  // ShaftBodyToTracker, EmBodyToTracker and ShaftToEmTracker also goes to `capture`.
  void SetHandEyeCapture(std::shared_ptr<HandEyeCapture> capture);

  SessionStatus status() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emtrust
