#include "IO/Config/CalibrationSummary.h"

#include <cmath>
#include <cstdio>

#include "IO/Config/CalibrationFile.h"

namespace emtrust {
namespace {

std::string Printed(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[128];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

CalibrationItem Item(std::string name, std::string value) {
  return {std::move(name), std::move(value), true};
}

CalibrationItem Missing(std::string name) { return {std::move(name), kNotCalibrated, false}; }

CalibrationItem RigidItem(std::string name, const std::optional<Rigid3>& pose,
                          const std::optional<double>& error_mm) {
  if (!pose) return Missing(std::move(name));
  std::string value = MatrixLines(pose->matrix());
  if (error_mm) value += Printed("\nerror %.3f mm", *error_mm);
  return Item(std::move(name), value);
}

CalibrationItem VectorItem(std::string name, const std::optional<Eigen::Vector3d>& v,
                           const char* unit) {
  if (!v) return Missing(std::move(name));
  return Item(std::move(name), Printed("%.3f, %.3f, %.3f", v->x(), v->y(), v->z()) + unit);
}

// ImageToTip holds the pixel size in its columns: rotation times spacing.
CalibrationItem ImageToTipItem(const std::optional<Eigen::Matrix4d>& imageToTip) {
  const char* name = "ImageToTip";
  if (!imageToTip) return Missing(name);
  const Eigen::Matrix3d block = imageToTip->topLeftCorner<3, 3>();
  return Item(name, MatrixLines(*imageToTip) + Printed("\npixel size %.4f × %.4f mm",
                                                       block.col(0).norm(), block.col(1).norm()));
}

void AddCamera(const std::optional<CameraIntrinsics>& camera, std::vector<CalibrationItem>* items) {
  if (!camera) {
    items->push_back(Missing("Camera intrinsics"));
    items->push_back(Missing("Camera distortion"));
    return;
  }
  items->push_back(Item("Camera intrinsics",
                        Printed("%.0f × %.0f px\n", camera->width_px, camera->height_px) +
                            Printed("focal length %.1f, %.1f px\n", camera->focalLength_px.x(),
                                    camera->focalLength_px.y()) +
                            Printed("principal point %.1f, %.1f px", camera->principalPoint_px.x(),
                                    camera->principalPoint_px.y())));
  const std::array<double, 5>& k = camera->distortion;
  items->push_back(
      Item("Camera distortion", Printed("k1 %.4f, k2 %.4f, k3 %.4f\n", k[0], k[1], k[4]) +
                                    Printed("p1 %.4f, p2 %.4f", k[2], k[3])));
}

}  // namespace

std::string MatrixLines(const Eigen::Matrix4d& matrix) {
  // A value that rounds to zero is shown as 0, never as −0 (orthonormalising leaves tiny ones).
  const auto shown = [](double value, double resolution) {
    return std::abs(value) < 0.5 * resolution ? 0.0 : value;
  };
  std::string lines;
  for (int row = 0; row < 4; ++row) {
    if (row > 0) lines += '\n';
    lines += Printed("%7.4f %7.4f %7.4f", shown(matrix(row, 0), 1e-4), shown(matrix(row, 1), 1e-4),
                     shown(matrix(row, 2), 1e-4)) +
             Printed(" %8.2f", shown(matrix(row, 3), 1e-2));
  }
  return lines;
}

std::vector<CalibrationItem> SummarizeCalibration(const PlusConfiguration& configuration) {
  const EMTrustCalibration calibration = ReadCalibration(configuration);
  std::vector<CalibrationItem> items;
  items.push_back(RigidItem("X = ShaftToShaftBody", calibration.shaftToShaftBody,
                            calibration.shaftToShaftBodyError_mm));
  items.push_back(RigidItem("Y = EmTrackerToEmBody", calibration.emTrackerToEmBody,
                            calibration.emTrackerToEmBodyError_mm));
  items.push_back(calibration.distrustThreshold
                      ? Item("Distrust threshold", Printed("%.3f", *calibration.distrustThreshold))
                      : Missing("Distrust threshold"));
  items.push_back(
      Item("Rotation weight", Printed("%.3g mm/°", calibration.rotationWeight_mmPerDeg)));
  items.push_back(Item("Redundancy method", ToString(calibration.redundancyMethod)));
  items.push_back(Item("Max pose gap", Printed("%.3g s", calibration.maxPoseGap_s)));
  items.push_back(VectorItem("Tip axis b", calibration.tipAxisBase_mm, " mm"));
  items.push_back(VectorItem("Tip axis d", calibration.tipAxisDirection, ""));
  items.push_back(ImageToTipItem(calibration.imageToTip));
  AddCamera(calibration.camera, &items);
  items.push_back(RigidItem("CameraToLapBody", calibration.cameraToLapBody, std::nullopt));
  items.push_back(RigidItem("TelescopeToLapBody", calibration.telescopeToLapBody, std::nullopt));
  items.push_back(
      RigidItem("TipToTipBody", calibration.tipToTipBody, calibration.tipToTipBodyError_mm));
  const std::vector<std::string> devices = configuration.DeviceIds();
  if (devices.empty()) items.push_back(Missing("Time offsets"));
  for (const std::string& device : devices) {
    const std::optional<double> offset_s = configuration.DeviceTimeOffset_s(device);
    std::string name = "Time offset " + device;  // its LocalTimeOffsetSec
    items.push_back(offset_s ? Item(std::move(name), Printed("%.4f s", *offset_s))
                             : Missing(std::move(name)));
  }
  return items;
}

}  // namespace emtrust
