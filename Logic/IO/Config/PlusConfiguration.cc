#include "IO/Config/PlusConfiguration.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust {
namespace {

constexpr const char* kRoot = "PlusConfiguration";

bool NamesMatch(const tinyxml2::XMLElement* transform, const std::string& from,
                const std::string& to) {
  const char* f = transform->Attribute("From");
  const char* t = transform->Attribute("To");
  return f != nullptr && t != nullptr && from == f && to == t;
}

}  // namespace

PlusConfiguration::PlusConfiguration()
    : document_(std::make_unique<tinyxml2::XMLDocument>()), sourceName_("(new configuration)") {
  tinyxml2::XMLElement* root = document_->NewElement(kRoot);
  root->SetAttribute("version", "2.1");
  document_->InsertEndChild(root);
}

PlusConfiguration::~PlusConfiguration() = default;
PlusConfiguration::PlusConfiguration(PlusConfiguration&&) noexcept = default;
PlusConfiguration& PlusConfiguration::operator=(PlusConfiguration&&) noexcept = default;

PlusConfiguration PlusConfiguration::Load(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "", "a readable PLUS configuration file", "no such file");
  std::ostringstream text;
  text << file.rdbuf();
  return Parse(text.str(), path);
}

PlusConfiguration PlusConfiguration::Parse(const std::string& text, const std::string& sourceName) {
  PlusConfiguration configuration;
  configuration.sourceName_ = sourceName;
  configuration.document_ = std::make_unique<tinyxml2::XMLDocument>();
  tinyxml2::XMLDocument& document = *configuration.document_;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(sourceName, "line " + std::to_string(document.ErrorLineNum()),
                     "well-formed XML", document.ErrorStr());
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != kRoot) {
    throw InputError(sourceName, "root element", "<PlusConfiguration>",
                     root == nullptr ? "none" : std::string("<") + root->Name() + ">");
  }
  return configuration;
}

std::string PlusConfiguration::ToString() const {
  tinyxml2::XMLPrinter printer;
  document_->Print(&printer);
  return printer.CStr();
}

void PlusConfiguration::Save(const std::string& path) const {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << ToString();
    if (!file.flush()) throw InputError(path, "", "a writable file", "write failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path, "", "a writable file", "could not replace it");
  }
}

tinyxml2::XMLElement* PlusConfiguration::Root() const { return document_->RootElement(); }

tinyxml2::XMLElement* PlusConfiguration::ChildOfRoot(const char* name, bool create) {
  tinyxml2::XMLElement* child = Root()->FirstChildElement(name);
  if (child == nullptr && create) child = Root()->InsertNewChildElement(name);
  return child;
}

std::string PlusConfiguration::Where(const tinyxml2::XMLElement* element) const {
  return sourceName_ + ": line " + std::to_string(element->GetLineNum()) + ": <" + element->Name() +
         ">";
}

std::vector<CoordinateDefinition> PlusConfiguration::CoordinateDefinitions() const {
  std::vector<CoordinateDefinition> definitions;
  const tinyxml2::XMLElement* parent = Root()->FirstChildElement("CoordinateDefinitions");
  if (parent == nullptr) return definitions;
  for (const tinyxml2::XMLElement* t = parent->FirstChildElement("Transform"); t != nullptr;
       t = t->NextSiblingElement("Transform")) {
    CoordinateDefinition definition;
    const char* from = t->Attribute("From");
    const char* to = t->Attribute("To");
    const char* matrix = t->Attribute("Matrix");
    if (from == nullptr || to == nullptr || *from == '\0' || *to == '\0') {
      throw InputError(Where(t), "From/To", "both frame names", "a missing one");
    }
    definition.from = from;
    definition.to = to;
    if (matrix == nullptr || !ParseMatrix16(matrix, &definition.matrix) ||
        !definition.matrix.allFinite()) {
      throw InputError(Where(t), "Matrix", "16 finite numbers",
                       matrix == nullptr ? "none" : matrix);
    }
    double error = 0.0;
    if (t->QueryDoubleAttribute("Error", &error) == tinyxml2::XML_SUCCESS) definition.error = error;
    if (const char* date = t->Attribute("Date")) definition.date = date;
    definitions.push_back(std::move(definition));
  }
  return definitions;
}

std::optional<CoordinateDefinition> PlusConfiguration::FindCoordinateDefinition(
    const std::string& from, const std::string& to) const {
  for (CoordinateDefinition& definition : CoordinateDefinitions()) {
    if (definition.from == from && definition.to == to) return definition;
  }
  return std::nullopt;
}

void PlusConfiguration::SetCoordinateDefinition(const CoordinateDefinition& definition) {
  tinyxml2::XMLElement* parent = ChildOfRoot("CoordinateDefinitions", true);
  tinyxml2::XMLElement* transform = parent->FirstChildElement("Transform");
  while (transform != nullptr && !NamesMatch(transform, definition.from, definition.to) &&
         !NamesMatch(transform, definition.to, definition.from)) {
    transform = transform->NextSiblingElement("Transform");
  }
  if (transform == nullptr) {
    transform = parent->InsertNewChildElement("Transform");
  } else {
    transform->DeleteAttribute("Error");
    transform->DeleteAttribute("Date");
  }
  transform->SetAttribute("From", definition.from.c_str());
  transform->SetAttribute("To", definition.to.c_str());
  transform->SetAttribute("Matrix", FormatMatrix16(definition.matrix).c_str());
  if (definition.error) transform->SetAttribute("Error", FormatNumber(*definition.error).c_str());
  if (!definition.date.empty()) transform->SetAttribute("Date", definition.date.c_str());
}

std::optional<double> PlusConfiguration::DeviceTimeOffset_s(const std::string& deviceId) const {
  const tinyxml2::XMLElement* collection = Root()->FirstChildElement("DataCollection");
  if (collection == nullptr) return std::nullopt;
  for (const tinyxml2::XMLElement* d = collection->FirstChildElement("Device"); d != nullptr;
       d = d->NextSiblingElement("Device")) {
    const char* id = d->Attribute("Id");
    if (id == nullptr || deviceId != id) continue;
    const char* text = d->Attribute("LocalTimeOffsetSec");
    if (text == nullptr) return std::nullopt;
    double offset_s = 0.0;
    if (!ParseNumber(text, &offset_s) || !std::isfinite(offset_s)) {
      throw InputError(Where(d), "LocalTimeOffsetSec", "a number of seconds", text);
    }
    return offset_s;
  }
  return std::nullopt;
}

std::vector<std::string> PlusConfiguration::DeviceIds() const {
  std::vector<std::string> ids;
  const tinyxml2::XMLElement* collection = Root()->FirstChildElement("DataCollection");
  if (collection == nullptr) return ids;
  for (const tinyxml2::XMLElement* d = collection->FirstChildElement("Device"); d != nullptr;
       d = d->NextSiblingElement("Device")) {
    if (d->Attribute("Id") != nullptr) ids.push_back(d->Attribute("Id"));
  }
  return ids;
}

void PlusConfiguration::SetDeviceTimeOffset_s(const std::string& deviceId, double offset_s) {
  tinyxml2::XMLElement* collection = ChildOfRoot("DataCollection", true);
  tinyxml2::XMLElement* device = collection->FirstChildElement("Device");
  while (device != nullptr &&
         (device->Attribute("Id") == nullptr || deviceId != device->Attribute("Id"))) {
    device = device->NextSiblingElement("Device");
  }
  if (device == nullptr) {
    device = collection->InsertNewChildElement("Device");
    device->SetAttribute("Id", deviceId.c_str());
  }
  device->SetAttribute("LocalTimeOffsetSec", FormatNumber(offset_s).c_str());
}

std::optional<std::string> PlusConfiguration::Attribute(const std::string& element,
                                                        const std::string& attribute) const {
  const tinyxml2::XMLElement* e = Root()->FirstChildElement(element.c_str());
  const char* value = e == nullptr ? nullptr : e->Attribute(attribute.c_str());
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

std::optional<double> PlusConfiguration::NumberAttribute(const std::string& element,
                                                         const std::string& attribute) const {
  const std::optional<std::string> text = Attribute(element, attribute);
  if (!text) return std::nullopt;
  double value = 0.0;
  if (!ParseNumber(*text, &value) || !std::isfinite(value)) {
    throw InputError(Where(Root()->FirstChildElement(element.c_str())), attribute, "a number",
                     *text);
  }
  return value;
}

void PlusConfiguration::SetAttribute(const std::string& element, const std::string& attribute,
                                     const std::string& value) {
  ChildOfRoot(element.c_str(), true)->SetAttribute(attribute.c_str(), value.c_str());
}

void PlusConfiguration::SetNumberAttribute(const std::string& element, const std::string& attribute,
                                           double value) {
  SetAttribute(element, attribute, FormatNumber(value));
}

}  // namespace emtrust
