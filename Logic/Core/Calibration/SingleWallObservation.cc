#include "Core/Calibration/SingleWallObservation.h"

#include <cmath>

#include "Core/Geometry/InputError.h"

namespace emtrust {

Eigen::Matrix4d ScaledImagePose::Matrix() const {
  const Eigen::Vector3d scale(spacing_mm.x(), spacing_mm.y(), 0.5 * spacing_mm.sum());
  Eigen::Matrix4d matrix = imageToTip.matrix();
  matrix.topLeftCorner<3, 3>() = imageToTip.linear() * scale.asDiagonal();
  return matrix;
}

ScaledImagePose ScaledImagePose::FromMatrix(const Eigen::Matrix4d& matrix,
                                            const std::string& source) {
  if (!matrix.allFinite()) throw InputError(source, "Matrix", "finite numbers", "NaN or inf");
  const Eigen::Matrix3d scaled = matrix.topLeftCorner<3, 3>();
  const Eigen::Vector3d scale = scaled.colwise().norm();
  if (scale.minCoeff() <= 0.0) {
    throw InputError(source, "Matrix", "columns scaled by positive pixel sizes", "a zero column");
  }
  Eigen::Matrix4d unscaled = matrix;
  unscaled.topLeftCorner<3, 3>() = scaled * scale.cwiseInverse().asDiagonal();
  ScaledImagePose pose;
  // Written with 6+ significant digits, so the rigid tolerance applies to the unscaled columns.
  pose.imageToTip = MakeRigid(unscaled, source + ": Matrix (columns divided by their lengths)");
  pose.spacing_mm = scale.head<2>();
  return pose;
}

}  // namespace emtrust
