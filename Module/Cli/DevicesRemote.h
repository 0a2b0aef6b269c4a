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

// PLUS's remote control as `emtrust devices` answers it on its server: RequestChannelIds and
// RequestDeviceIds from `devices`, StartRecording and StopRecording for each VirtualCapture among
// them, GetTransform and UpdateTransform on `transforms`. One line per command on stderr.
class DevicesRemote {
 public:
  // `server` must outlive this.
  DevicesRemote(IgtlServer& server, std::vector<ListedDevice> devices,
                std::shared_ptr<TransformRepository> transforms);
  ~DevicesRemote();  // stops answering, then finishes the recordings under way

  // Any thread: what the server broadcasts, for the recordings under way.
  void Record(const Message& message);
  // The captures with EnableCapturingOnStart="TRUE" start recording, as PlusServer's do.
  void StartCapturingOnStart();

 private:
  std::vector<std::unique_ptr<VirtualCapture>> captures_;
  std::unique_ptr<CommandService> service_;  // after captures_: destroyed before them
};

}  // namespace emtrust::cli
