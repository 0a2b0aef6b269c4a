#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace emtrust {

// One `<CoordinateDefinitions><Transform From=".." To=".." Matrix=".." Error=".." Date=".."/>`.
struct CoordinateDefinition {
  std::string from;
  std::string to;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  std::optional<double> error;
  std::string date;  // PLUS writes "YYYY.MM.DD HH:MM:SS"
};

// A PLUS configuration file (`<PlusConfiguration>`), read and updated in place: what EMTrust
// does not touch (devices, server settings, comments) is kept as it was, so a calibration can be
// added to a device-set file that PlusServer also reads.
class PlusConfiguration {
 public:
  PlusConfiguration();  // an empty `<PlusConfiguration version="2.1">`
  ~PlusConfiguration();
  PlusConfiguration(PlusConfiguration&&) noexcept;
  PlusConfiguration& operator=(PlusConfiguration&&) noexcept;

  // Throws InputError naming the file (and line) when it is missing, not XML, or its root
  // element is not PlusConfiguration.
  static PlusConfiguration Load(const std::string& path);
  static PlusConfiguration Parse(const std::string& text, const std::string& sourceName);

  // Writes to a temporary file beside `path` and renames it over `path`, so a reader never sees
  // half a file. Throws InputError naming the file on failure.
  void Save(const std::string& path) const;
  std::string ToString() const;

  // All transforms of CoordinateDefinitions, in file order. Throws InputError naming the file,
  // line and attribute for a missing From/To or a Matrix that is not 16 finite numbers.
  std::vector<CoordinateDefinition> CoordinateDefinitions() const;
  std::optional<CoordinateDefinition> FindCoordinateDefinition(const std::string& from,
                                                               const std::string& to) const;
  // Replaces the From/To transform if present (either direction is replaced), else appends.
  void SetCoordinateDefinition(const CoordinateDefinition& definition);

  // `LocalTimeOffsetSec` of `<DataCollection><Device Id="deviceId">`, if given.
  std::optional<double> DeviceTimeOffset_s(const std::string& deviceId) const;
  // The Id of every `<DataCollection><Device>`, in file order (devices without an Id left out).
  std::vector<std::string> DeviceIds() const;
  // Sets it, creating DataCollection and the Device element when they are absent.
  void SetDeviceTimeOffset_s(const std::string& deviceId, double offset_s);

  // Attributes of EMTrust's own top-level element (e.g. `<EMTrust DistrustThreshold="..."/>`).
  std::optional<std::string> Attribute(const std::string& element,
                                       const std::string& attribute) const;
  // A number attribute: nullopt when absent; throws InputError when present but not a number.
  std::optional<double> NumberAttribute(const std::string& element,
                                        const std::string& attribute) const;
  void SetAttribute(const std::string& element, const std::string& attribute,
                    const std::string& value);
  void SetNumberAttribute(const std::string& element, const std::string& attribute, double value);

  // The whole XML document, for layers that read device sets (servers, simulators).
  const tinyxml2::XMLDocument& document() const { return *document_; }
  const std::string& sourceName() const { return sourceName_; }

 private:
  tinyxml2::XMLElement* Root() const;
  tinyxml2::XMLElement* ChildOfRoot(const char* name, bool create);
  std::string Where(const tinyxml2::XMLElement* element) const;

  std::unique_ptr<tinyxml2::XMLDocument> document_;
  std::string sourceName_;
};

}  // namespace emtrust
