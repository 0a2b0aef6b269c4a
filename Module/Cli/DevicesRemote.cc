#include "DevicesRemote.h"

#include <chrono>
#include <cstdio>

#include "Core/Geometry/InputError.h"
#include "IGTL/Remote/IdCommands.h"

namespace emtrust::cli {
namespace {

void Log(const std::string& line) {
  // The service's lines are "<Command> <id> from client <n>: <outcome>" or "malformed ...".
  const bool malformed = line.rfind("malformed", 0) == 0;
  std::fprintf(stderr, "emtrust devices: %s%s\n", malformed ? "" : "command ", line.c_str());
}

void LogFiles(const VirtualCapture& capture, const std::vector<RecordedFile>& files) {
  for (const RecordedFile& file : files) {
    std::fprintf(stderr, "emtrust devices: %s recorded %zu frames to %s\n",
                 capture.deviceId().c_str(), file.frames, file.path.c_str());
  }
}

}  // namespace

DevicesRemote::DevicesRemote(const std::vector<IgtlServer*>& servers,
                             std::vector<ListedDevice> devices,
                             std::shared_ptr<TransformRepository> transforms) {
  std::vector<RemoteDevice> remote;
  std::vector<CaptureControl> controls;
  for (const ListedDevice& device : devices) {
    remote.push_back({device.id, device.type, device.outputChannels});
    if (!device.capture) continue;
    captures_.push_back(std::make_unique<VirtualCapture>(device.id, *device.capture));
    controls.push_back(captures_.back()->Control());
  }
  for (IgtlServer* server : servers) {
    CommandDispatcher dispatcher;
    AddIdCommands(&dispatcher, remote);
    AddCaptureCommands(&dispatcher, controls);
    AddTransformCommands(&dispatcher, transforms);
    services_.push_back(std::make_unique<CommandService>(*server, std::move(dispatcher), Log));
  }
}

DevicesRemote::~DevicesRemote() {
  services_.clear();
  for (const auto& capture : captures_) LogFiles(*capture, capture->Stop());
}

void DevicesRemote::Record(const Message& message) {
  for (const auto& capture : captures_) capture->Record(message);
}

void DevicesRemote::StartCapturingOnStart() {
  const double now_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  for (const auto& capture : captures_) {
    if (!capture->settings().enableCapturingOnStart) continue;
    const std::string path = StampedFilename(capture->settings().baseFilename, now_s);
    capture->Start(path);
    std::fprintf(stderr, "emtrust devices: %s recording to %s (EnableCapturingOnStart)\n",
                 capture->deviceId().c_str(), path.c_str());
  }
}

}  // namespace emtrust::cli
