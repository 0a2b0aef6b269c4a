#pragma once

#include <Eigen/Core>
#include <string>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// One B-scan of a single-wall (membrane or tank-bottom) calibration: the pose of the probe's
// sensor when the frame was taken and two points of the wall's line in the image, in pixels
// (x right, y down, origin at the first pixel's centre). Two points fix a line, so more points of
// the same fitted line would add no information; they are best taken far apart (the ends of the
// detected line).
struct SingleWallObservation {
  Rigid3 tipToReference = Rigid3::Identity();  // e.g. TipToEmTracker, ProbeToReference
  Eigen::Vector2d first_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_px = Eigen::Vector2d::Zero();
};

// The B-scan's pixel frame in the probe sensor's frame: a rigid pose and the two pixel scales.
// A pixel (u, v) lies at imageToTip · (u·spacing.x, v·spacing.y, 0).
struct ScaledImagePose {
  Rigid3 imageToTip = Rigid3::Identity();
  Eigen::Vector2d spacing_mm = Eigen::Vector2d::Ones();  // mm per pixel along x and y

  Eigen::Vector3d PixelToTip(const Eigen::Vector2d& pixel) const {
    return imageToTip * Eigen::Vector3d(pixel.x() * spacing_mm.x(), pixel.y() * spacing_mm.y(), 0);
  }
  // As PLUS stores ImageToProbe: the rotation's columns scaled by the pixel size (the third by
  // the mean of the two, so that a voxel of a reconstructed volume is roughly cubic).
  Eigen::Matrix4d Matrix() const;
  // The inverse of Matrix(); throws InputError naming `source` unless the columns are orthogonal,
  // right-handed and scaled by positive finite factors.
  static ScaledImagePose FromMatrix(const Eigen::Matrix4d& matrix, const std::string& source);
};

// A plane n·x = distance in the reference frame, n a unit vector.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double distance_mm = 0.0;

  double SignedDistance(const Eigen::Vector3d& point_mm) const {
    return normal.dot(point_mm) - distance_mm;
  }
};

}  // namespace emtrust
