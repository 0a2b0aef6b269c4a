#include "BridgeSetup.h"

#include <unistd.h>

#include <chrono>
#include <sstream>

#include "IO/Config/CalibrationFile.h"

namespace emtrust::benchmarks {

namespace {

// The rig's calibration as `run` reads it, with no device time offsets: its results carry the
// upstream stamps. With the camera, so that video frames get the B-scan drawn into them.
void SaveRigCalibration(const testing::OnlineRig& rig, const std::string& path) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = rig.settings.distrust.shaftToShaftBody;
  calibration.emTrackerToEmBody = rig.settings.distrust.emTrackerToEmBody;
  calibration.distrustThreshold = rig.settings.distrust.threshold;
  calibration.redundancyMethod = rig.settings.distrust.redundancyMethod;
  calibration.imageToTip = rig.settings.imageToTip->Matrix();
  calibration.cameraToLapBody = rig.settings.cameraToLapBody;
  const CameraModel& camera = *rig.settings.camera;
  CameraIntrinsics intrinsics;
  intrinsics.width_px = camera.width_px();
  intrinsics.height_px = camera.height_px();
  intrinsics.focalLength_px = {camera.fx_px(), camera.fy_px()};
  intrinsics.principalPoint_px = {camera.cx_px(), camera.cy_px()};
  const LensDistortion& d = camera.distortion();
  intrinsics.distortion = {d.k1, d.k2, d.p1, d.p2, d.k3};
  calibration.camera = intrinsics;
  PlusConfiguration configuration;
  WriteCalibration(calibration, &configuration);
  configuration.Save(path);
}

}  // namespace

BridgeSetup::BridgeSetup()
    : folder_(std::filesystem::temp_directory_path() /
              ("emtrust_bridge_benchmark_" + std::to_string(getpid()))) {
  std::filesystem::create_directories(folder_);
  SaveRigCalibration(rig_, (folder_ / "calibration.xml").string());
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
