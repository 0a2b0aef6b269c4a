#include "IGTL/Devices/PlusServerConfig.h"

#include <tinyxml2.h>

#include <filesystem>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/TransformName.h"

namespace emtrust {
namespace {

using tinyxml2::XMLElement;

// Names the place of an element the way PlusConfiguration's own errors do.
class Locator {
 public:
  explicit Locator(std::string source) : source_(std::move(source)) {}
  std::string operator()(const XMLElement* element) const {
    return source_ + ": line " + std::to_string(element->GetLineNum()) + ": <" + element->Name() +
           ">";
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::string RequiredAttribute(const XMLElement* element, const char* attribute,
                              const Locator& where) {
  const char* value = element->Attribute(attribute);
  if (value == nullptr || *value == '\0') {
    throw InputError(where(element), attribute, "a non-empty name", "none");
  }
  return value;
}

// PLUS writes booleans as "TRUE"/"FALSE" and "true"/"false".
bool BoolAttribute(const XMLElement* element, const char* attribute, bool absent,
                   const Locator& where) {
  const char* value = element->Attribute(attribute);
  if (value == nullptr) return absent;
  const std::string text = value;
  if (text == "TRUE" || text == "true" || text == "True") return true;
  if (text == "FALSE" || text == "false" || text == "False") return false;
  throw InputError(where(element), attribute, "TRUE or FALSE", text);
}

std::optional<std::uint16_t> PortAttribute(const XMLElement* server, const Locator& where) {
  const char* text = server->Attribute("ListeningPort");
  if (text == nullptr) return std::nullopt;
  int port = 0;
  if (server->QueryIntAttribute("ListeningPort", &port) != tinyxml2::XML_SUCCESS || port < 1 ||
      port > 65535) {
    throw InputError(where(server), "ListeningPort", "a port from 1 to 65535", text);
  }
  return static_cast<std::uint16_t>(port);
}

void ReadMessageTypes(const XMLElement* clientInfo, const Locator& where,
                      PlusServerConfig* config) {
  const XMLElement* types = clientInfo->FirstChildElement("MessageTypes");
  if (types == nullptr) {
    throw InputError(where(clientInfo), "MessageTypes", "a <MessageTypes> element", "none");
  }
  for (const XMLElement* m = types->FirstChildElement("Message"); m != nullptr;
       m = m->NextSiblingElement("Message")) {
    const std::string type = RequiredAttribute(m, "Type", where);
    if (type == "TRANSFORM") {
      config->sendTransforms = true;
    } else if (type == "IMAGE") {
      config->sendImages = true;
    } else {
      throw InputError(where(m), "Type", "TRANSFORM or IMAGE (what emtrust devices serves)", type);
    }
  }
}

void ReadTransformNames(const XMLElement* clientInfo, const Locator& where,
                        PlusServerConfig* config) {
  const XMLElement* names = clientInfo->FirstChildElement("TransformNames");
  if (names == nullptr) return;
  for (const XMLElement* t = names->FirstChildElement("Transform"); t != nullptr;
       t = t->NextSiblingElement("Transform")) {
    const std::string name = RequiredAttribute(t, "Name", where);
    RequireWireName(name, where(t) + ": Name");
    TransformName parsed;
    if (!TransformName::TryParse(name, &parsed)) {
      throw InputError(where(t), "Name", "a PLUS transform name such as ProbeToReference", name);
    }
    config->transformNames.push_back(name);
  }
}

void ReadImageNames(const XMLElement* clientInfo, const Locator& where, PlusServerConfig* config) {
  const XMLElement* names = clientInfo->FirstChildElement("ImageNames");
  if (names == nullptr) return;
  for (const XMLElement* i = names->FirstChildElement("Image"); i != nullptr;
       i = i->NextSiblingElement("Image")) {
    ServedImage image{RequiredAttribute(i, "Name", where),
                      RequiredAttribute(i, "EmbeddedTransformToFrame", where)};
    RequireWireName(image.DeviceName(), where(i) + ": Name and EmbeddedTransformToFrame");
    config->images.push_back(image);
  }
}

std::optional<SavedDataSource> ReadSavedDataSource(const XMLElement* root, const Locator& where) {
  const XMLElement* collection = root->FirstChildElement("DataCollection");
  if (collection == nullptr) return std::nullopt;
  for (const XMLElement* d = collection->FirstChildElement("Device"); d != nullptr;
       d = d->NextSiblingElement("Device")) {
    const char* type = d->Attribute("Type");
    if (type == nullptr || std::string(type) != "SavedDataSource") continue;
    // PLUS looks the file up in its data folder; ours is the folder of the configuration.
    const std::filesystem::path folder = std::filesystem::path(where.source()).parent_path();
    return SavedDataSource{(folder / RequiredAttribute(d, "SequenceFile", where)).string(),
                           BoolAttribute(d, "RepeatEnabled", false, where)};
  }
  return std::nullopt;
}

// One <PlusOpenIGTLinkServer>.
PlusServerConfig ReadServer(const PlusConfiguration& configuration, const XMLElement* server,
                            const Locator& where) {
  const XMLElement* clientInfo = server->FirstChildElement("DefaultClientInfo");
  if (clientInfo == nullptr) {
    throw InputError(where(server), "DefaultClientInfo", "a <DefaultClientInfo> element", "none");
  }
  PlusServerConfig config;
  config.listeningPort = PortAttribute(server, where);
  config.sendValidTransformsOnly = BoolAttribute(server, "SendValidTransformsOnly", true, where);
  ReadMessageTypes(clientInfo, where, &config);
  ReadTransformNames(clientInfo, where, &config);
  ReadImageNames(clientInfo, where, &config);
  config.coordinateDefinitions = configuration.CoordinateDefinitions();
  config.savedDataSource = ReadSavedDataSource(configuration.document().RootElement(), where);
  return config;
}

}  // namespace

std::vector<PlusServerConfig> ReadPlusServerConfigs(const PlusConfiguration& configuration) {
  const Locator where(configuration.sourceName());
  const XMLElement* root = configuration.document().RootElement();
  std::vector<PlusServerConfig> configs;
  for (const XMLElement* server = root->FirstChildElement("PlusOpenIGTLinkServer");
       server != nullptr; server = server->NextSiblingElement("PlusOpenIGTLinkServer")) {
    configs.push_back(ReadServer(configuration, server, where));
    for (std::size_t i = 0; i + 1 < configs.size(); ++i) {
      if (configs[i].listeningPort && configs[i].listeningPort == configs.back().listeningPort) {
        throw InputError(where(server), "ListeningPort",
                         "a port of its own for each PlusOpenIGTLinkServer",
                         std::to_string(*configs.back().listeningPort) + ", as server " +
                             std::to_string(i + 1) + " has");
      }
    }
  }
  if (configs.empty()) {
    throw InputError(where(root), "PlusOpenIGTLinkServer", "a <PlusOpenIGTLinkServer> element",
                     "none");
  }
  return configs;
}

PlusServerConfig ReadPlusServerConfig(const PlusConfiguration& configuration) {
  return ReadPlusServerConfigs(configuration).front();
}

std::vector<PlusServerConfig> LoadPlusServerConfigs(const std::string& path) {
  return ReadPlusServerConfigs(PlusConfiguration::Load(path));
}

PlusServerConfig LoadPlusServerConfig(const std::string& path) {
  return ReadPlusServerConfig(PlusConfiguration::Load(path));
}

}  // namespace emtrust
