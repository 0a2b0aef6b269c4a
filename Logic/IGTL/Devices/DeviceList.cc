#include "IGTL/Devices/DeviceList.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

using tinyxml2::XMLElement;

// "file: line 12: <Device>", as PlusConfiguration and PlusServerConfig name places.
std::string Where(const std::string& source, const XMLElement* element) {
  return source + ": line " + std::to_string(element->GetLineNum()) + ": <" + element->Name() + ">";
}

std::string Required(const std::string& source, const XMLElement* element, const char* attribute) {
  const char* value = element->Attribute(attribute);
  if (value == nullptr || *value == '\0') {
    throw InputError(Where(source, element), attribute, "a non-empty value", "none");
  }
  return value;
}

std::vector<std::string> OutputChannels(const std::string& source, const XMLElement* device) {
  std::vector<std::string> channels;
  const XMLElement* list = device->FirstChildElement("OutputChannels");
  if (list == nullptr) return channels;
  for (const XMLElement* c = list->FirstChildElement("OutputChannel"); c != nullptr;
       c = c->NextSiblingElement("OutputChannel")) {
    channels.push_back(Required(source, c, "Id"));
  }
  return channels;
}

VirtualCaptureSettings CaptureSettings(const std::string& source, const XMLElement* device) {
  VirtualCaptureSettings settings;
  if (const char* base = device->Attribute("BaseFilename"); base != nullptr && *base != '\0') {
    settings.baseFilename = base;
  }
  if (const char* start = device->Attribute("EnableCapturingOnStart")) {
    std::string text = start;
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (text != "TRUE" && text != "FALSE") {
      throw InputError(Where(source, device), "EnableCapturingOnStart", "TRUE or FALSE", start);
    }
    settings.enableCapturingOnStart = text == "TRUE";
  }
  return settings;
}

ListedDevice ReadDevice(const std::string& source, const XMLElement* element) {
  ListedDevice device;
  device.id = Required(source, element, "Id");
  device.type = Required(source, element, "Type");
  device.outputChannels = OutputChannels(source, element);
  if (device.type == "VirtualCapture") device.capture = CaptureSettings(source, element);
  return device;
}

}  // namespace

std::vector<ListedDevice> ReadDeviceList(const PlusConfiguration& configuration) {
  const std::string& source = configuration.sourceName();
  std::vector<ListedDevice> devices;
  const XMLElement* collection =
      configuration.document().RootElement()->FirstChildElement("DataCollection");
  if (collection == nullptr) return devices;
  for (const XMLElement* d = collection->FirstChildElement("Device"); d != nullptr;
       d = d->NextSiblingElement("Device")) {
    ListedDevice device = ReadDevice(source, d);
    for (const ListedDevice& earlier : devices) {
      if (earlier.id == device.id) {
        throw InputError(Where(source, d), "Id", "an Id no other Device has", device.id);
      }
    }
    devices.push_back(std::move(device));
  }
  return devices;
}

std::vector<ListedDevice> DefaultDeviceList() {
  return WithCaptureDevice({{"TrackedVideoDevice", "SavedDataSource", {"TrackedVideoStream"}, {}}});
}

std::vector<ListedDevice> WithCaptureDevice(std::vector<ListedDevice> devices) {
  const bool hasCapture = std::any_of(devices.begin(), devices.end(),
                                      [](const ListedDevice& d) { return d.capture.has_value(); });
  if (!hasCapture) {
    ListedDevice capture{"CaptureDevice", "VirtualCapture", {}, VirtualCaptureSettings{}};
    for (int n = 2; std::any_of(devices.begin(), devices.end(),
                                [&](const ListedDevice& d) { return d.id == capture.id; });
         ++n) {
      capture.id = "CaptureDevice" + std::to_string(n);
    }
    devices.push_back(std::move(capture));
  }
  return devices;
}

}  // namespace emtrust
