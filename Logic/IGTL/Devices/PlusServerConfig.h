#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// One `<ImageNames><Image Name=".." EmbeddedTransformToFrame=".."/>`: the image frame to send
// and the frame its embedded matrix maps to. PlusServer names the message "<Name>_<Frame>".
struct ServedImage {
  std::string name;   // e.g. "Image"
  std::string frame;  // e.g. "Reference"
  std::string DeviceName() const { return name + "_" + frame; }
};

// The recording a `<Device Type="SavedDataSource" SequenceFile=".." RepeatEnabled="..">` replays.
struct SavedDataSource {
  std::string sequenceFile;  // resolved against the configuration file's folder
  bool repeat = false;
};

// What `<PlusOpenIGTLinkServer>` of a PLUS device-set file asks a server to send, with the
// `<CoordinateDefinitions>` that the requested transforms may be computed through.
struct PlusServerConfig {
  std::optional<std::uint16_t> listeningPort;
  bool sendValidTransformsOnly = true;  // PlusServer's default too
  bool sendTransforms = false;          // `<Message Type="TRANSFORM"/>` listed
  bool sendImages = false;              // `<Message Type="IMAGE"/>` listed
  std::vector<std::string> transformNames;
  std::vector<ServedImage> images;
  std::vector<CoordinateDefinition> coordinateDefinitions;
  std::optional<SavedDataSource> savedDataSource;
};

// Reads the server part of a device-set file. Throws InputError naming the file, line, element
// and attribute when PlusOpenIGTLinkServer or DefaultClientInfo is missing, a port is not 1 to
// 65535, a message type is not TRANSFORM or IMAGE (the only ones served), or a name that goes
// on the wire is empty or longer than 20 characters.
PlusServerConfig ReadPlusServerConfig(const PlusConfiguration& configuration);
PlusServerConfig LoadPlusServerConfig(const std::string& path);

// Every <PlusOpenIGTLinkServer> of the device set, in file order, each read as above: PlusServer
// starts a server for each, on its own port (a set whose laparoscope video goes out apart from
// the tracking has two). Also throws InputError for two servers on one ListeningPort.
std::vector<PlusServerConfig> ReadPlusServerConfigs(const PlusConfiguration& configuration);
std::vector<PlusServerConfig> LoadPlusServerConfigs(const std::string& path);

}  // namespace emtrust
