#include "IGTL/Remote/IdCommands.h"

#include <algorithm>
#include <memory>

namespace emtrust {

namespace {

CommandReply IdList(const std::vector<std::string>& ids) {
  std::string joined;
  Metadata pairs;
  for (const std::string& id : ids) {
    joined += (joined.empty() ? "" : ",") + id;
    pairs.emplace_back(id, id);
  }
  return CommandReply::Success(joined, std::move(pairs));
}

}  // namespace

void AddIdCommands(CommandDispatcher* dispatcher, std::vector<RemoteDevice> devices) {
  auto shared = std::make_shared<const std::vector<RemoteDevice>>(std::move(devices));
  dispatcher->Add("RequestChannelIds", [shared](const RemoteCommand&) {
    std::vector<std::string> channels;
    for (const RemoteDevice& device : *shared) {
      channels.insert(channels.end(), device.outputChannels.begin(), device.outputChannels.end());
    }
    return IdList(channels);
  });
  dispatcher->Add("RequestDeviceIds", [shared](const RemoteCommand& command) {
    const std::string* type = command.Attribute("DeviceType");
    std::vector<std::string> ids;
    for (const RemoteDevice& device : *shared) {
      if (!type || type->empty() || EqualsIgnoringCase(device.type, *type))
        ids.push_back(device.id);
    }
    return IdList(ids);
  });
}

}  // namespace emtrust
