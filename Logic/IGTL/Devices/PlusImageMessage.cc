#include "IGTL/Devices/PlusImageMessage.h"

#include <cmath>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

namespace {

// igtl_image_get_matrix's norm of a wire axis: squares, sum and root in single precision.
float FloatNorm(const Eigen::Vector3f& axis) {
  return std::sqrt(axis.x() * axis.x() + axis.y() * axis.y() + axis.z() * axis.z());
}

}  // namespace

std::optional<ImageMessage> MakePlusImageMessage(const std::string& deviceName,
                                                 const DeviceImage& image,
                                                 const Eigen::Matrix4d& imageToReference,
                                                 double timestamp_s) {
  if (!imageToReference.allFinite()) return std::nullopt;
  Eigen::Vector3d spacing_mm;
  Eigen::Matrix4d directions = Eigen::Matrix4d::Identity();
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3f axis = imageToReference.block<3, 1>(0, c).cast<float>();
    const float norm = FloatNorm(axis);
    if (!(norm > 0.0f)) return std::nullopt;
    spacing_mm(c) = norm;
    directions.block<3, 1>(0, c) = (axis / norm).cast<double>();
  }
  // A mirrored calibration (determinant −1) is common for B-scans and goes on the wire as it is.
  const RigidStatus status = CheckRigid(directions).status;
  if (status != RigidStatus::kOk && status != RigidStatus::kReflection) return std::nullopt;
  const Eigen::Vector4d centre =
      imageToReference * Eigen::Vector4d(0.5 * (image.width - 1), 0.5 * (image.height - 1), 0, 1);
  const Eigen::Vector3d halfExtent_mm(0.5 * (image.width - 1) * spacing_mm.x(),
                                      0.5 * (image.height - 1) * spacing_mm.y(), 0.0);
  ImageMessage message;
  message.deviceName = deviceName;
  message.timestamp_s = timestamp_s;
  message.format = image.format;
  message.width = image.width;
  message.height = image.height;
  message.spacing_mm = spacing_mm;
  // Kept as read, not orthonormalised, so that the wire carries PLUS's matrix to float precision.
  message.imageToReference.matrix() = directions;
  message.imageToReference.translation() = centre.head<3>().cast<float>().cast<double>() -
                                           directions.topLeftCorner<3, 3>() * halfExtent_mm;
  if (image.pixels) message.pixels = *image.pixels;
  return message;
}

}  // namespace emtrust
