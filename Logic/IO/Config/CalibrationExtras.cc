#include "IO/Config/CalibrationExtras.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust {
namespace {

constexpr const char* kEmTrust = "EMTrust";
constexpr const char* kCamera = "EMTrustCamera";

// `count` finite numbers from attribute `attribute` of `element`, or an empty vector if absent.
std::vector<double> Numbers(const PlusConfiguration& configuration, const char* element,
                            const char* attribute, std::size_t count) {
  const std::optional<std::string> text = configuration.Attribute(element, attribute);
  if (!text) return {};
  std::vector<double> numbers;
  std::istringstream stream(*text);
  std::string word;
  double value = 0.0;
  while (stream >> word && ParseNumber(word, &value) && std::isfinite(value)) {
    numbers.push_back(value);
  }
  if (numbers.size() != count || !stream.eof()) {
    throw InputError(configuration.sourceName(), std::string("<") + element + " " + attribute + ">",
                     std::to_string(count) + " numbers separated by spaces", *text);
  }
  return numbers;
}

std::string Text(const double* values, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) text += (i ? " " : "") + FormatNumber(values[i]);
  return text;
}

// ImageToTip: a rotation with its columns scaled by the pixel spacing; any direction in the file.
std::optional<Eigen::Matrix4d> ReadImageToTip(const PlusConfiguration& configuration) {
  std::optional<CoordinateDefinition> definition =
      configuration.FindCoordinateDefinition("Image", "Tip");
  bool inverted = false;
  if (!definition) {
    definition = configuration.FindCoordinateDefinition("Tip", "Image");
    inverted = true;
  }
  if (!definition) return std::nullopt;
  Eigen::Matrix4d matrix = definition->matrix;
  if (inverted) matrix = matrix.inverse().eval();
  const Eigen::Matrix3d block = matrix.topLeftCorner<3, 3>();
  const Eigen::Vector3d scale = block.colwise().norm();
  const Eigen::Matrix3d rotation = block * scale.cwiseInverse().asDiagonal();
  if (scale.minCoeff() <= 0.0 ||
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-3) {
    throw InputError(configuration.sourceName(), "CoordinateDefinitions: ImageToTip",
                     "a rotation with scaled columns (pixel spacing)", "another matrix");
  }
  return matrix;
}

}  // namespace

void ReadCalibrationExtras(const PlusConfiguration& configuration,
                           EMTrustCalibration* calibration) {
  if (const auto b = Numbers(configuration, kEmTrust, "TipAxisBaseMm", 3); !b.empty()) {
    calibration->tipAxisBase_mm = Eigen::Vector3d(b[0], b[1], b[2]);
  }
  if (const auto d = Numbers(configuration, kEmTrust, "TipAxisDirection", 3); !d.empty()) {
    calibration->tipAxisDirection = Eigen::Vector3d(d[0], d[1], d[2]).normalized();
  }
  calibration->imageToTip = ReadImageToTip(configuration);
  if (auto camera = configuration.FindCoordinateDefinition("Camera", "LapBody")) {
    calibration->cameraToLapBody =
        MakeRigid(camera->matrix,
                  configuration.sourceName() + ": CoordinateDefinitions: " + "CameraToLapBody");
  }
  if (auto telescope = configuration.FindCoordinateDefinition("Telescope", "LapBody")) {
    calibration->telescopeToLapBody =
        MakeRigid(telescope->matrix,
                  configuration.sourceName() + ": CoordinateDefinitions: TelescopeToLapBody");
  }
  const auto size = Numbers(configuration, kCamera, "Width", 1);
  if (size.empty()) return;
  CameraIntrinsics camera;
  camera.width_px = int(size[0]);
  camera.height_px = int(Numbers(configuration, kCamera, "Height", 1).at(0));
  const auto f = Numbers(configuration, kCamera, "FocalLengthPx", 2);
  const auto c = Numbers(configuration, kCamera, "PrincipalPointPx", 2);
  const auto k = Numbers(configuration, kCamera, "Distortion", 5);
  camera.focalLength_px = Eigen::Vector2d(f.at(0), f.at(1));
  camera.principalPoint_px = Eigen::Vector2d(c.at(0), c.at(1));
  std::copy(k.begin(), k.end(), camera.distortion.begin());
  calibration->camera = camera;
}

void WriteCalibrationExtras(const EMTrustCalibration& calibration,
                            PlusConfiguration* configuration) {
  if (calibration.tipAxisBase_mm) {
    configuration->SetAttribute(kEmTrust, "TipAxisBaseMm",
                                Text(calibration.tipAxisBase_mm->data(), 3));
  }
  if (calibration.tipAxisDirection) {
    configuration->SetAttribute(kEmTrust, "TipAxisDirection",
                                Text(calibration.tipAxisDirection->data(), 3));
  }
  auto define = [&](const char* from, const char* to, const Eigen::Matrix4d& matrix) {
    CoordinateDefinition definition;
    definition.from = from;
    definition.to = to;
    definition.matrix = matrix;
    definition.date = PlusDateNow();
    configuration->SetCoordinateDefinition(definition);
  };
  if (calibration.imageToTip) define("Image", "Tip", *calibration.imageToTip);
  if (calibration.cameraToLapBody)
    define("Camera", "LapBody", calibration.cameraToLapBody->matrix());
  if (calibration.telescopeToLapBody)
    define("Telescope", "LapBody", calibration.telescopeToLapBody->matrix());
  if (!calibration.camera) return;
  const CameraIntrinsics& camera = *calibration.camera;
  configuration->SetNumberAttribute(kCamera, "Width", camera.width_px);
  configuration->SetNumberAttribute(kCamera, "Height", camera.height_px);
  configuration->SetAttribute(kCamera, "FocalLengthPx", Text(camera.focalLength_px.data(), 2));
  configuration->SetAttribute(kCamera, "PrincipalPointPx",
                              Text(camera.principalPoint_px.data(), 2));
  configuration->SetAttribute(kCamera, "Distortion", Text(camera.distortion.data(), 5));
}

}  // namespace emtrust
