#include "BridgeSetup.h"

#include <unistd.h>

#include <chrono>
#include <sstream>

namespace emtrust::benchmarks {

BridgeSetup::BridgeSetup()
    : folder_(std::filesystem::temp_directory_path() /
              ("emtrust_bridge_benchmark_" + std::to_string(getpid()))) {
  std::filesystem::create_directories(folder_);
  // The rig's calibration as `run` reads it, with no device time offsets: its results carry the
  // upstream stamps. With the camera, so that video frames get the B-scan drawn into them.
  testing::RigCalibrationFile(rig_, true).Save((folder_ / "calibration.xml").string());
}

BridgeSetup::~BridgeSetup() { std::filesystem::remove_all(folder_); }

const BridgeSetup& BridgeSetup::Get() {
  static const BridgeSetup setup;
  return setup;
}

std::unique_ptr<testing::ChildProcess> BridgeSetup::StartBridge(
    const std::vector<std::uint16_t>& upstreamPorts, int listens) const {
  std::vector<std::string> arguments{"run"};
  for (const std::uint16_t port : upstreamPorts) {
    arguments.insert(arguments.end(), {"--upstream", "127.0.0.1:" + std::to_string(port)});
  }
  for (int i = 0; i < listens; ++i) arguments.insert(arguments.end(), {"--listen", "0"});
  arguments.insert(arguments.end(), {"--calibration", (folder_ / "calibration.xml").string()});
  return std::make_unique<testing::ChildProcess>(arguments, folder_ / "run.txt");
}

std::unique_ptr<IgtlServer> StartUpstream(std::uint16_t port) {
  IgtlServerOptions options;
  options.port = port;
  options.maxQueuedPerClient = 1 << 14;
  options.smallMessageBytes = 0;  // first in first out, as PlusServer sends
  options.limits.maxBodyBytes = 64u << 20;
  auto server = std::make_unique<IgtlServer>(options);
  server->Start();
  return server;
}

bool ConnectedOnce(const IgtlServer& server) {
  return server.WaitFor([](const IgtlServerStats& s) { return s.connectedClients == 1; },
                        std::chrono::seconds(20));
}

IgtlClientOptions DownstreamOptions(std::uint16_t port) {
  IgtlClientOptions options;
  options.port = port;
  options.maxQueued = 1 << 16;
  options.limits.maxBodyBytes = 64u << 20;
  return options;
}

std::string FirstDropReport(const testing::ChildProcess& bridge) {
  std::istringstream errors(bridge.Errors());
  std::string line;
  while (std::getline(errors, line)) {
    if (line.find("dropped") != std::string::npos) return line;
  }
  return "";
}

}  // namespace emtrust::benchmarks
