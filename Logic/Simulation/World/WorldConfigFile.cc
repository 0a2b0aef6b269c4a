#include "Simulation/World/WorldConfigFile.h"

#include <tinyxml2.h>

#include <cstring>
#include <sstream>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust::world {
namespace {

using tinyxml2::XMLElement;

// Reads the attributes of one child element of the device, each into its field if present.
class ElementReader {
 public:
  ElementReader(const PlusConfiguration& configuration, const XMLElement* device, const char* name)
      : configuration_(configuration), element_(device->FirstChildElement(name)), name_(name) {}

  void Number(const char* attribute, double* value, bool positive = false) const {
    std::vector<double> numbers;
    if (!Numbers(attribute, 1, &numbers)) return;
    if (positive && !(numbers[0] > 0.0)) Fail(attribute, "a number > 0");
    *value = numbers[0];
  }
  void Integer(const char* attribute, int* value) const {
    double number = *value;
    Number(attribute, &number, true);
    if (number != double(int(number))) Fail(attribute, "a whole number > 0");
    *value = int(number);
  }
  void Vector2(const char* attribute, Eigen::Vector2d* value) const {
    std::vector<double> n;
    if (Numbers(attribute, 2, &n)) *value = Eigen::Vector2d(n[0], n[1]);
  }
  void Vector3(const char* attribute, Eigen::Vector3d* value) const {
    std::vector<double> n;
    if (Numbers(attribute, 3, &n)) *value = Eigen::Vector3d(n[0], n[1], n[2]);
  }
  void Unit3(const char* attribute, Eigen::Vector3d* value) const {
    Vector3(attribute, value);
    if (value->norm() < 1e-9) Fail(attribute, "a non-zero direction");
    value->normalize();
  }
  void Array5(const char* attribute, std::array<double, 5>* value) const {
    std::vector<double> n;
    if (Numbers(attribute, 5, &n)) std::copy(n.begin(), n.end(), value->begin());
  }
  void Pose(const char* attribute, Rigid3* value) const {
    const char* text = Text(attribute);
    if (text == nullptr) return;
    Eigen::Matrix4d matrix;
    if (!ParseMatrix16(text, &matrix)) Fail(attribute, "16 numbers (a 4x4 matrix, row-major)");
    *value = MakeRigid(matrix, Where(attribute));
  }
  [[noreturn]] void Fail(const char* attribute, const std::string& expected) const {
    throw InputError(Where(attribute), "", expected, Text(attribute) ? Text(attribute) : "");
  }
  void Shape(const char* attribute, TipShape* shape) const {
    const char* text = Text(attribute);
    if (text != nullptr && !ParseTipShape(text, shape))
      Fail(attribute, "arc, hinge or two-sections");
  }
  void Fraction(const char* attribute, double* value) const {
    Number(attribute, value);
    if (!(*value > 0.0 && *value < 1.0)) Fail(attribute, "a number between 0 and 1");
  }
  void Clock(StreamClock* clock) const {
    Number("RateHz", &clock->rate_Hz, true);
    Number("LatencySec", &clock->latency_s);
    Number("JitterSec", &clock->jitter_s);
    if (clock->jitter_s < 0.0) Fail("JitterSec", "a number ≥ 0");
  }
  void Noise(PoseNoise* noise) const {
    Number("NoisePositionMm", &noise->position_mm);
    Number("NoiseRotationDeg", &noise->rotation_deg);
    if (noise->position_mm < 0.0) Fail("NoisePositionMm", "a number ≥ 0");
    if (noise->rotation_deg < 0.0) Fail("NoiseRotationDeg", "a number ≥ 0");
  }

 private:
  const char* Text(const char* attribute) const {
    return element_ == nullptr ? nullptr : element_->Attribute(attribute);
  }
  bool Numbers(const char* attribute, std::size_t count, std::vector<double>* numbers) const {
    const char* text = Text(attribute);
    if (text == nullptr) return false;
    std::istringstream stream(text);
    std::string word;
    while (stream >> word) {
      double value = 0.0;
      if (!ParseNumber(word, &value) || !std::isfinite(value)) break;
      numbers->push_back(value);
    }
    if (numbers->size() != count || !stream.eof()) {
      Fail(attribute, count == 1 ? std::string("a number")
                                 : std::to_string(count) + " numbers separated by spaces");
    }
    return true;
  }
  std::string Where(const char* attribute) const {
    return configuration_.sourceName() + ": line " + std::to_string(element_->GetLineNum()) +
           ": <" + name_ + " " + attribute + ">";
  }

  const PlusConfiguration& configuration_;
  const XMLElement* element_;
  std::string name_;
};

const XMLElement* SimulatorDevice(const PlusConfiguration& configuration) {
  const XMLElement* root = configuration.document().RootElement();
  const XMLElement* collection = root ? root->FirstChildElement("DataCollection") : nullptr;
  for (const XMLElement* device = collection ? collection->FirstChildElement("Device") : nullptr;
       device != nullptr; device = device->NextSiblingElement("Device")) {
    const char* type = device->Attribute("Type");
    if (type != nullptr && std::strcmp(type, kSimulatorDeviceId) == 0) return device;
  }
  return nullptr;
}

const XMLElement* FindDevice(const PlusConfiguration& configuration) {
  if (const XMLElement* device = SimulatorDevice(configuration)) return device;
  throw InputError(configuration.sourceName(), "<DataCollection><Device>",
                   std::string("a Device with Type=\"") + kSimulatorDeviceId + "\"", "none");
}

}  // namespace

bool HasSimulatorDevice(const PlusConfiguration& configuration) {
  return SimulatorDevice(configuration) != nullptr;
}

WorldConfig ReadWorldConfig(const PlusConfiguration& configuration) {
  const XMLElement* device = FindDevice(configuration);
  WorldConfig config = DefaultWorldConfig();
  const ElementReader setup(configuration, device, "Setup");
  setup.Pose("EmBodyToTracker", &config.emBodyToTracker);
  setup.Pose("ShaftToShaftBody", &config.shaftToShaftBody);
  setup.Pose("EmTrackerToEmBody", &config.emTrackerToEmBody);
  const ElementReader volume(configuration, device, "WorkingVolume");
  volume.Vector3("MinMm", &config.volume.min_mm);
  volume.Vector3("MaxMm", &config.volume.max_mm);
  const ElementReader optical(configuration, device, "OpticalTracker");
  optical.Clock(&config.opticalClock);
  optical.Noise(&config.opticalNoise);
  const ElementReader em(configuration, device, "EmTracker");
  em.Clock(&config.emClock);
  em.Noise(&config.emNoise);
  em.Number("MaxFitResidual", &config.maxFitResidual, true);
  TransducerGeometry& transducer = config.transducer;
  const ElementReader tip(configuration, device, "Transducer");
  tip.Number("DiameterMm", &transducer.diameter_mm, true);
  tip.Number("BendLengthMm", &transducer.bendLength_mm, true);
  tip.Number("MaxBendDeg", &transducer.maxBend_deg, true);
  tip.Shape("Shape", &transducer.shape);
  tip.Fraction("ProximalLengthFraction", &transducer.proximalLengthFraction);
  tip.Fraction("ProximalBendShare", &transducer.proximalBendShare);
  tip.Number("SlackDeg", &transducer.slack_deg);
  if (transducer.slack_deg < 0.0) tip.Fail("SlackDeg", "a number ≥ 0");
  tip.Pose("ShaftToBendBase", &transducer.shaftToBendBase);
  tip.Pose("TipToBendEnd", &transducer.tipToBendEnd);
  tip.Pose("TipToTipBody", &transducer.tipToTipBody);
  const ElementReader plate(configuration, device, "Plate");
  plate.Vector3("PointMm", &config.plate.point_mm);
  plate.Unit3("Normal", &config.plate.normal);
  plate.Number("Reflection", &config.plate.reflection);
  const ElementReader rod(configuration, device, "Rod");
  rod.Number("DiameterMm", &config.rod.diameter_mm, true);
  rod.Number("LengthMm", &config.rod.length_mm, true);
  rod.Number("PolarizabilityMm3", &config.rod.polarizability_mm3);
  LaparoscopeGeometry& lap = config.laparoscope;
  const ElementReader laparoscope(configuration, device, "Laparoscope");
  laparoscope.Vector3("TelescopeAxisPointMm", &lap.telescopeAxisPoint_mm);
  laparoscope.Unit3("TelescopeAxis", &lap.telescopeAxis);
  laparoscope.Pose("CameraToLapBody", &lap.cameraToLapBody);
  laparoscope.Pose("TelescopeToLapBody", &lap.telescopeToLapBody);
  laparoscope.Integer("Width", &lap.width_px);
  laparoscope.Integer("Height", &lap.height_px);
  laparoscope.Vector2("FocalLengthPx", &lap.focalLength_px);
  laparoscope.Vector2("PrincipalPointPx", &lap.principalPoint_px);
  laparoscope.Array5("Distortion", &lap.distortion);
  laparoscope.Clock(&lap.clock);
  UltrasoundGeometry& us = config.ultrasound;
  const ElementReader ultrasound(configuration, device, "Ultrasound");
  ultrasound.Integer("Width", &us.width_px);
  ultrasound.Integer("Height", &us.height_px);
  ultrasound.Vector2("PixelSpacingMm", &us.pixelSpacing_mm);
  ultrasound.Pose("ImageToTip", &us.imageToTipRigid);
  ultrasound.Clock(&us.clock);
  return config;
}

}  // namespace emtrust::world
