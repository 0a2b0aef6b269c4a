#pragma once

#include <string>
#include <vector>

#include "IGTL/Remote/CommandDispatcher.h"

namespace emtrust {

// A device of the server's device set, as RequestDeviceIds lists it.
struct RemoteDevice {
  std::string id;    // "CaptureDevice"
  std::string type;  // PLUS's device type: "VirtualCapture", "SavedDataSource", ...
  std::vector<std::string> outputChannels;
};

// RequestChannelIds and RequestDeviceIds as PlusServer answers them (PlusLib's
// vtkPlusRequestIdsCommand; the words are ours): every device's output channels; the devices,
// those of one DeviceType (compared without regard to case) when it is given. The ids go
// comma-separated into Message, which Slicer's Plus Remote splits, and as id=id pairs into the
// metadata, which PLUS's OpenIGTLink 3 clients read.
void AddIdCommands(CommandDispatcher* dispatcher, std::vector<RemoteDevice> devices);

}  // namespace emtrust
