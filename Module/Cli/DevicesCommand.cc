// emtrust devices (--config FILE | --replay FILE | both) [--port N] [--address A] [--repeat]
//                 [--scenario NAME] [--seed N] [--truth FILE]:
// a PlusServer-style OpenIGTLink server over a recording or the live simulator
// (ARCHITECTURE §4-5), answering PLUS's remote control (DevicesRemote).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "DevicesRemote.h"
#include "IGTL/Devices/DeviceList.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "IGTL/Devices/ReplaySource.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/ServePlanSlot.h"
#include "IGTL/Devices/Streamer.h"
#include "IGTL/Devices/TransformResolver.h"
#include "IGTL/IgtlServer.h"
#include "IO/Sequence/SequenceAppender.h"
#include "IO/Sequence/SequenceStream.h"
#include "Simulation/Live/SimulatorSource.h"
#include "Simulation/World/WorldConfigFile.h"
#include "StopSignal.h"

namespace emtrust::cli {
namespace {

struct DevicesArguments {
  std::string config;
  std::string replay;
  std::optional<int> port;
  std::string address = "127.0.0.1";
  bool repeat = false;
  double speed = 1.0;
  std::string scenario = "freehand";
  std::uint64_t seed = 1;
  std::string truth;
};

// The simulator when the config describes it (a Device of Type="EMTrustSimulator") and no
// recording is given.
bool ServesSimulator(const DevicesArguments& arguments,
                     const std::optional<PlusServerConfig>& config) {
  if (!config || !arguments.replay.empty() || config->savedDataSource) return false;
  return world::HasSimulatorDevice(PlusConfiguration::Load(arguments.config));
}

// The recording to replay: --replay, else the config's SavedDataSource.
std::string RecordingPath(const DevicesArguments& arguments,
                          const std::optional<PlusServerConfig>& config) {
  if (!arguments.replay.empty()) return arguments.replay;
  if (config && config->savedDataSource) return config->savedDataSource->sequenceFile;
  throw InputError(arguments.config, "DataCollection",
                   "a <Device Type=\"SavedDataSource\" SequenceFile=\"..\"/> to replay, a "
                   "<Device Type=\"EMTrustSimulator\"/>, or --replay FILE",
                   "none");
}

// What to serve, and its name for messages.
std::unique_ptr<DeviceSource> MakeSource(const DevicesArguments& arguments,
                                         const std::optional<PlusServerConfig>& config,
                                         std::string* sourceName) {
  if (ServesSimulator(arguments, config)) {
    *sourceName = "the simulator (" + arguments.scenario + ")";
    const world::WorldConfig world =
        world::ReadWorldConfig(PlusConfiguration::Load(arguments.config));
    return std::make_unique<world::SimulatorSource>(world, arguments.scenario, arguments.seed);
  }
  *sourceName = RecordingPath(arguments, config);
  const bool repeat =
      arguments.repeat || (arguments.replay.empty() && config->savedDataSource->repeat);
  return std::make_unique<ReplaySource>(SequenceStream(*sourceName), repeat, *sourceName);
}

void PrintPlan(const ServePlan& plan) {
  std::string text;
  for (const auto& t : plan.transforms()) {
    const bool direct = t.chain.hops.size() == 1 && !t.chain.hops[0].inverted;
    text += " TRANSFORM " + (direct ? t.deviceName : t.chain.Describe()) + ";";
  }
  for (const auto& i : plan.images()) text += " IMAGE " + i.deviceName + ";";
  std::fprintf(stderr, "emtrust devices: serving%s\n", text.empty() ? " nothing" : text.c_str());
}

// Server `index` of the device set: --port for the first and the ports after it for the others
// (0: any free port for each), else the config's ListeningPort, else 18944 and on.
std::uint16_t ListeningPort(const DevicesArguments& arguments,
                            const std::vector<PlusServerConfig>& configs, std::size_t index) {
  if (arguments.port) {
    return *arguments.port == 0 ? 0 : static_cast<std::uint16_t>(*arguments.port + int(index));
  }
  if (index < configs.size() && configs[index].listeningPort) return *configs[index].listeningPort;
  return static_cast<std::uint16_t>(kDefaultIgtlPort + index);
}

// The simulator's ground truth of every sample that has some, stamped as its messages were
// sent: the key under which a client finds the truth of what it received (`emtrust report`).
// Its header is rewritten every second, so a killed server loses at most the last second.
std::unique_ptr<SequenceAppender> TruthRecorder(const DevicesArguments& arguments,
                                                const std::optional<PlusServerConfig>& config,
                                                Streamer* streamer) {
  if (arguments.truth.empty()) return nullptr;
  if (!ServesSimulator(arguments, config)) {
    throw InputError("--truth", "",
                     "the simulator (--config with a Device of Type EMTrustSimulator)",
                     arguments.replay.empty() ? arguments.config : arguments.replay);
  }
  auto recorder = std::make_unique<SequenceAppender>(arguments.truth, ImageGeometry{});
  streamer->SetSentSampleSink(
      [recorder = recorder.get()](const DeviceSample& sample, double sent_s) {
        if (sample.truthTransforms.empty() && sample.truthFields.empty()) return;
        SequenceFrame frame;
        frame.timestamp_s = sent_s;
        frame.transforms = sample.truthTransforms;
        frame.fields = sample.truthFields;
        recorder->Append(frame);
      });
  return recorder;
}

// What RequestDeviceIds lists: the device set's devices, with a capture device for the
// simulator; without a device set, a PlusServer replaying a recording (DefaultDeviceList).
std::vector<ListedDevice> Devices(const DevicesArguments& arguments,
                                  const std::optional<PlusServerConfig>& config) {
  if (!config) return DefaultDeviceList();
  std::vector<ListedDevice> devices = ReadDeviceList(PlusConfiguration::Load(arguments.config));
  return ServesSimulator(arguments, config) ? WithCaptureDevice(std::move(devices)) : devices;
}

// The CoordinateDefinitions as GetTransform and UpdateTransform see them. An update builds the
// plan anew, so that what is computed through the definition is sent changed from the next
// sample on; an update that makes a loop (RequireNoNewLoop) or leaves a served transform
// without a chain is refused, and the plan stays as it was.
std::shared_ptr<TransformRepository> Transforms(const DevicesArguments& arguments,
                                                const std::vector<PlusServerConfig>& configs,
                                                const DeviceSource& source,
                                                const std::vector<ServePlanSlot*>& plans) {
  std::vector<CoordinateDefinition> definitions;
  if (!configs.empty()) definitions = configs.front().coordinateDefinitions;
  const std::vector<std::string> measured = source.TransformNames();
  // Called under the repository's lock, one update at a time. Every server's plan is made anew
  // before any is replaced: one that cannot be leaves them all as they were.
  auto rebuild = [&arguments, configs, &source, plans, measured,
                  current = definitions](const std::vector<CoordinateDefinition>& updated) mutable {
    RequireNoNewLoop(measured, current, updated);
    std::vector<ServePlan> rebuilt;
    for (PlusServerConfig served : configs) {
      served.coordinateDefinitions = updated;
      rebuilt.push_back(ServePlan::FromConfig(served, source, arguments.config));
    }
    for (std::size_t i = 0; i < rebuilt.size(); ++i) plans[i]->Replace(std::move(rebuilt[i]));
    current = updated;
  };
  return std::make_shared<TransformRepository>(definitions, measured, std::move(rebuild));
}

void Run(const DevicesArguments& arguments) {
  std::vector<PlusServerConfig> configs;
  if (!arguments.config.empty()) configs = LoadPlusServerConfigs(arguments.config);
  std::optional<PlusServerConfig> config;
  if (!configs.empty()) config = configs.front();
  std::string sourceName;
  const std::unique_ptr<DeviceSource> source = MakeSource(arguments, config, &sourceName);
  // One plan and one server for each PlusOpenIGTLinkServer, as PlusServer starts them.
  std::vector<std::unique_ptr<ServePlanSlot>> plans;
  if (configs.empty()) {
    plans.push_back(std::make_unique<ServePlanSlot>(ServePlan::Everything(*source, sourceName)));
  }
  for (const PlusServerConfig& served : configs) {
    plans.push_back(
        std::make_unique<ServePlanSlot>(ServePlan::FromConfig(served, *source, arguments.config)));
  }
  std::vector<std::unique_ptr<IgtlServer>> servers;
  std::vector<IgtlServer*> served;
  std::vector<ServePlanSlot*> slots;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    PrintPlan(*plans[i]->Current());
    IgtlServerOptions options;
    options.address = arguments.address;
    options.port = ListeningPort(arguments, configs, i);
    // As PlusServer sends: first in first out, tracking and images alike (a stand-in that put
    // its transforms ahead of its frames would be kinder to its clients than the peer it
    // replaces).
    options.smallMessageBytes = 0;
    servers.push_back(std::make_unique<IgtlServer>(options));
    served.push_back(servers.back().get());
    slots.push_back(plans[i].get());
  }
  DevicesRemote remote(served, Devices(arguments, config),
                       Transforms(arguments, configs, *source, slots));
  SystemStreamClock clock;
  // Recordings get what clients get, message for message.
  // What went to at least one client, by device name: what a client connected from the start
  // has (the lanes' threads call the sinks at once).
  std::mutex deliveredMutex;
  std::map<std::string, std::uint64_t> delivered;
  std::vector<StreamOutput> outputs;
  for (std::size_t i = 0; i < servers.size(); ++i) {
    outputs.push_back({plans[i].get(), [server = servers[i].get(), &remote, &deliveredMutex,
                                        &delivered](const Message& message) {
                         if (server->Broadcast(message) > 0) {
                           std::lock_guard<std::mutex> lock(deliveredMutex);
                           ++delivered[DeviceName(message)];
                         }
                         remote.Record(message);
                       }});
  }
  Streamer streamer(*source, std::move(outputs), clock);
  if (arguments.speed != 1.0) streamer.SetSpeed(arguments.speed);
  // Before listening: a refused --truth must not look like a server that started.
  const std::unique_ptr<SequenceAppender> truth = TruthRecorder(arguments, config, &streamer);
  remote.StartCapturingOnStart();
  InstallStopHandlers();
  for (const auto& server : servers) {
    server->Start();
    std::fprintf(stderr, "emtrust devices: listening on %s:%u\n", arguments.address.c_str(),
                 unsigned(server->port()));
  }
  const StreamStats stats = streamer.Run(stopRequested);
  if (truth) truth->Close();
  if (stats.sourceEnded) {
    // Like PlusServer after a recording without repeat: connections stay up until stopped.
    std::fprintf(stderr, "emtrust devices: end of %s after %llu frames; Ctrl-C to stop\n",
                 sourceName.c_str(), static_cast<unsigned long long>(stats.samples));
    clock.SleepUntil(1e300, stopRequested);
  }
  std::uint64_t clients = 0;
  for (const auto& server : servers) {
    clients += server->stats().acceptedClients;
    server->Stop();
  }
  std::fprintf(
      stderr, "emtrust devices: stopped after %llu frames, %llu messages; %llu clients served\n",
      static_cast<unsigned long long>(stats.samples),
      static_cast<unsigned long long>(stats.messages), static_cast<unsigned long long>(clients));
  std::string sent;
  for (const auto& [name, count] : stats.messagesOf) {
    sent += (sent.empty() ? "" : ", ") + name + " " + std::to_string(count);
  }
  std::fprintf(stderr, "emtrust devices: sent %s\n", sent.empty() ? "nothing" : sent.c_str());
  std::string got;
  for (const auto& [name, count] : delivered) {
    got += (got.empty() ? "" : ", ") + name + " " + std::to_string(count);
  }
  std::fprintf(stderr, "emtrust devices: to a client %s\n", got.empty() ? "nothing" : got.c_str());
}

}  // namespace

void AddDevicesCommand(CLI::App& app) {
  auto arguments = std::make_shared<DevicesArguments>();
  CLI::App* devices = app.add_subcommand(
      "devices",
      "OpenIGTLink device server that behaves like PlusServer: streams a recording's TRANSFORM "
      "and IMAGE messages at their recorded pace to every connected client, or runs the "
      "built-in simulator live when the --config file describes it (Device Type "
      "EMTrustSimulator): every device at its own rate and latency, B-scans and laparoscope "
      "video rendered as they are sent. With --replay "
      "alone it serves every transform and image under its own name; with --config, the "
      "device set's PlusOpenIGTLinkServer chooses the names and computes them through its "
      "CoordinateDefinitions. Answers PLUS's remote control (Slicer's Plus Remote, "
      "PlusServerRemoteControl; STRING CMD_<id> or COMMAND) as PlusServer does: "
      "RequestChannelIds, RequestDeviceIds [DeviceType], StartRecording / StopRecording of "
      "each VirtualCapture device (what is sent, to an .igs.mha in the working folder; "
      "without OutputFilename its BaseFilename with date and time; EnableCapturingOnStart "
      "honoured), GetTransform / UpdateTransform of the CoordinateDefinitions (in memory; "
      "what is computed through them changes from the next frame; measured transforms "
      "refused). Without a device set it lists a SavedDataSource TrackedVideoDevice (channel "
      "TrackedVideoStream) and a VirtualCapture CaptureDevice (BaseFilename "
      "Recording.igs.mha); the simulator's device set gets that CaptureDevice when it has no "
      "VirtualCapture. Stops on Ctrl-C or SIGTERM.");
  devices->add_option("--config", arguments->config,
                      "PLUS device-set file with a PlusOpenIGTLinkServer element");
  devices->add_option("--replay", arguments->replay,
                      "PLUS sequence file to replay (default: the config's SavedDataSource)");
  devices
      ->add_option("--port", arguments->port,
                   "TCP port; 0 lets the system choose (default: the config's "
                   "ListeningPort, else 18944)")
      ->check(CLI::Range(0, 65535));
  devices->add_option("--address", arguments->address, "Address to listen on")
      ->capture_default_str();
  devices->add_flag("--repeat", arguments->repeat, "Start the recording over at its end");
  devices
      ->add_option("--speed", arguments->speed,
                   "Run the source this many times faster than real time: every interval, the "
                   "devices' latencies included, shortened by it (a soak test of hours in less)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  devices
      ->add_option(
          "--scenario", arguments->scenario,
          "Simulator: the scenario to run, over and over (freehand, paper-protocol, mild-protocol, "
          "handeye-calibration, tipaxis-calibration, bending-calibration, ultrasound-calibration)")
      ->capture_default_str();
  devices->add_option("--seed", arguments->seed, "Simulator: seed of the noise and the motion")
      ->capture_default_str();
  devices->add_option("--truth", arguments->truth,
                      "Simulator: record the ground truth of every EM sample (TipTrueToTracker, "
                      "ShaftTrueToTracker, TipError_mm, Distortion) to this .igs.mha, stamped as "
                      "the sample's messages were sent");
  devices->callback([arguments] {
    if (arguments->config.empty() && arguments->replay.empty()) {
      throw CLI::ValidationError("devices", "give --config FILE, --replay FILE or both");
    }
    Run(*arguments);
  });
}

}  // namespace emtrust::cli
