#pragma once

#include <memory>
#include <string>
#include <vector>

#include "IGTL/Devices/DeviceList.h"
#include "IGTL/IgtlServer.h"
#include "IGTL/Remote/CommandService.h"
#include "IGTL/Remote/TransformCommands.h"
#include "VirtualCapture.h"

namespace emtrust::cli {

// PLUS's remote control as `emtrust devices` answers it on each of its servers: RequestChannelIds
// and RequestDeviceIds from `devices`, StartRecording and StopRecording for each VirtualCapture
// among them (which records what every server sends), GetTransform and UpdateTransform on
// `transforms`. One line per command on stderr.
class DevicesRemote {
 public:
  // The servers must outlive this.
  DevicesRemote(const std::vector<IgtlServer*>& servers, std::vector<ListedDevice> devices,
                std::shared_ptr<TransformRepository> transforms);
  ~DevicesRemote();  // stops answering, then finishes the recordings under way

  // Any thread: what the server broadcasts, for the recordings under way.
  void Record(const Message& message);
  // The captures with EnableCapturingOnStart="TRUE" start recording, as PlusServer's do.
  void StartCapturingOnStart();

 private:
  std::vector<std::unique_ptr<VirtualCapture>> captures_;
  std::vector<std::unique_ptr<CommandService>> services_;  // destroyed before captures_
};

}  // namespace emtrust::cli
