#include "IGTL/Devices/PlusImageMessage.h"

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

std::optional<ImageMessage> MakePlusImageMessage(const std::string& deviceName,
                                                 const DeviceImage& image,
                                                 const Eigen::Matrix4d& imageToReference,
                                                 double timestamp_s) {
  if (!imageToReference.allFinite()) return std::nullopt;
  const Eigen::Vector3d spacing_mm = imageToReference.topLeftCorner<3, 3>().colwise().norm();
  if ((spacing_mm.array() <= 0.0).any()) return std::nullopt;
  Eigen::Matrix4d directions = imageToReference;
  directions.topLeftCorner<3, 3>() *= spacing_mm.cwiseInverse().asDiagonal();
  // A mirrored calibration (determinant −1) is common for B-scans and goes on the wire as it is.
  const RigidStatus status = CheckRigid(directions).status;
  if (status != RigidStatus::kOk && status != RigidStatus::kReflection) return std::nullopt;
  ImageMessage message;
  message.deviceName = deviceName;
  message.timestamp_s = timestamp_s;
  message.format = image.format;
  message.width = image.width;
  message.height = image.height;
  message.spacing_mm = spacing_mm;
  // Kept as given, not orthonormalised, so that the wire carries PLUS's matrix to float precision.
  message.imageToReference.matrix() = directions;
  if (image.pixels) message.pixels = *image.pixels;
  return message;
}

}  // namespace emtrust
