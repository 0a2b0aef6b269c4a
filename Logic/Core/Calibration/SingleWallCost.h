#pragma once

// The single-wall problem for Ceres: its parameters, residual and uncertainty (private to the
// calibration library).

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>

#include <Eigen/Geometry>

#include "Core/Calibration/SingleWallInitialisation.h"
#include "Core/Geometry/RigidTransform.h"

namespace emtrust::singlewall_internal {

// Signed distance (mm) of one line point from the wall: the pixel (u, v) scaled to millimetres,
// taken to Tip by ImageToTip (quaternion, translation), to the reference frame by the
// observation's TipToReference, and measured along the wall's unit normal n as n·x − d.
struct WallDistance {
  WallDistance(const Rigid3& tipToReference, const Eigen::Vector2d& pixel)
      : rotation(tipToReference.linear()), position(tipToReference.translation()), pixel(pixel) {}

  template <typename T>
  bool operator()(const T* imageRotation, const T* imageTranslation, const T* spacing,
                  const T* normal, const T* distance, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(imageRotation);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(imageTranslation);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> n(normal);
    const Eigen::Matrix<T, 3, 1> inImage(spacing[0] * pixel.x(), spacing[1] * pixel.y(), T(0));
    const Eigen::Matrix<T, 3, 1> inReference =
        rotation.cast<T>() * (q * inImage + t) + position.cast<T>();
    residual[0] = n.dot(inReference) - distance[0];
    return true;
  }

  static ceres::CostFunction* Create(const Rigid3& tipToReference, const Eigen::Vector2d& pixel) {
    return new ceres::AutoDiffCostFunction<WallDistance, 1, 4, 3, 2, 3, 1>(
        new WallDistance(tipToReference, pixel));
  }

  Eigen::Matrix3d rotation;
  Eigen::Vector3d position;
  Eigen::Vector2d pixel;
};

// The unknowns as Ceres parameter blocks.
struct Parameters {
  explicit Parameters(const SingleWallStart& start)
      : rotation(start.image.imageToTip.linear()),
        translation(start.image.imageToTip.translation()),
        spacing(start.image.spacing_mm),
        normal(start.wall.normal),
        distance(start.wall.distance_mm) {}

  ScaledImagePose Image() const {
    ScaledImagePose image;
    image.imageToTip = Rigid3::Identity();
    image.imageToTip.linear() = rotation.normalized().toRotationMatrix();
    image.imageToTip.translation() = translation;
    image.spacing_mm = spacing;
    return image;
  }
  Plane Wall() const { return {normal.normalized(), distance}; }

  Eigen::Quaterniond rotation;
  Eigen::Vector3d translation;
  Eigen::Vector2d spacing;
  Eigen::Vector3d normal;
  double distance;
};

// The largest 1-sigma position uncertainty, in Tip, of the image's four corners (pixels 0 and
// imageSize_px): the solved problem's covariance (Ceres, in the manifolds' tangent spaces)
// scaled by the residual variance and propagated through the corner's position by numerical
// differentiation along the same tangent directions. Infinite when the covariance is singular.
double CornerUncertainty_mm(ceres::Problem& problem, Parameters& parameters,
                            double residualVariance, const Eigen::Vector2d& imageSize_px);

}  // namespace emtrust::singlewall_internal
