#pragma once

#include <optional>
#include <string>
#include <vector>

#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// What a `<Device Type="VirtualCapture">` records to and when.
struct VirtualCaptureSettings {
  // StartRecording without OutputFilename records to this name stamped with date and time.
  std::string baseFilename = "Recording.igs.mha";
  bool enableCapturingOnStart = false;  // PLUS starts recording at start-up when TRUE
};

// One `<DataCollection><Device>` of a PLUS device set, as the remote control lists it.
struct ListedDevice {
  std::string id;    // "CaptureDevice"
  std::string type;  // "VirtualCapture", "SavedDataSource", ...
  std::vector<std::string> outputChannels;
  std::optional<VirtualCaptureSettings> capture;  // VirtualCapture devices only
};

// The devices of the device set in document order; none when it has no DataCollection. Throws
// InputError naming the file, line, element and attribute for a Device without Id or Type, an Id
// used twice, an OutputChannel without Id, or an EnableCapturingOnStart that is not TRUE or
// FALSE.
std::vector<ListedDevice> ReadDeviceList(const PlusConfiguration& configuration);

// What `emtrust devices` lists without a device set (--replay alone), like a PlusServer that
// replays a recording: a SavedDataSource "TrackedVideoDevice" with the channel
// "TrackedVideoStream", and a VirtualCapture "CaptureDevice".
std::vector<ListedDevice> DefaultDeviceList();

// `devices` with a VirtualCapture "CaptureDevice" added at the end unless one is there: the
// simulator's device set has none, and recording is what a client asks of it.
std::vector<ListedDevice> WithCaptureDevice(std::vector<ListedDevice> devices);

}  // namespace emtrust
