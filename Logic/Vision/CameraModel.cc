#include "Vision/CameraModel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

constexpr const char* kSource = "camera model";

void RequireFinite(const char* field, double value) {
  if (!std::isfinite(value)) throw InputError(kSource, field, "a finite number", "not finite");
}

void RequirePositive(const char* field, double value) {
  RequireFinite(field, value);
  if (!(value > 0.0)) throw InputError(kSource, field, "> 0", std::to_string(value));
}

double RadialFactor(const LensDistortion& d, double r2) {
  return 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
}

constexpr double kMaximumRadius = 10.0;  // 168° half angle: no laparoscope sees wider

// The inverse of the radial distortion is unique only while the distorted radius grows with
// the undistorted one. Walks outward in small steps to the first fold, or to kMaximumRadius;
// the tangential terms, two orders smaller, are left out.
double MonotonicRadius(const LensDistortion& d) {
  constexpr double kStep = 1e-3;
  double previous = 0.0;
  for (double r = kStep; r <= kMaximumRadius; r += kStep) {
    const double distorted = r * RadialFactor(d, r * r);
    if (distorted <= previous) return r - kStep;
    previous = distorted;
  }
  return kMaximumRadius;
}

// Returns MonotonicRadius, after checking that the image corners lie inside it.
double RequireInvertibleOutToCorners(const LensDistortion& d, double farthestCorner) {
  const double radius = MonotonicRadius(d);
  if (radius * RadialFactor(d, radius * radius) >= farthestCorner) return radius;
  if (radius < kMaximumRadius) {
    throw InputError(kSource, "distortion (k1, k2, k3)",
                     "a distorted radius growing out to the image corners",
                     "a fold at normalised radius " + std::to_string(radius));
  }
  throw InputError(kSource, "distortion (k1, k2, k3)", "image corners inside the lens model",
                   "corners beyond normalised radius " + std::to_string(kMaximumRadius));
}

}  // namespace

CameraModel::CameraModel(int width_px, int height_px, double fx_px, double fy_px, double cx_px,
                         double cy_px, const LensDistortion& distortion)
    : width_px_(width_px),
      height_px_(height_px),
      fx_px_(fx_px),
      fy_px_(fy_px),
      cx_px_(cx_px),
      cy_px_(cy_px),
      distortion_(distortion) {
  if (width_px <= 0 || height_px <= 0) {
    throw InputError(kSource, "image size", "width and height > 0",
                     std::to_string(width_px) + " x " + std::to_string(height_px));
  }
  RequirePositive("fx", fx_px);
  RequirePositive("fy", fy_px);
  RequireFinite("cx", cx_px);
  RequireFinite("cy", cy_px);
  RequireFinite("k1", distortion.k1);
  RequireFinite("k2", distortion.k2);
  RequireFinite("p1", distortion.p1);
  RequireFinite("p2", distortion.p2);
  RequireFinite("k3", distortion.k3);
  double farthest = 0.0;
  for (double x : {-0.5, width_px - 0.5}) {
    for (double y : {-0.5, height_px - 0.5}) {
      farthest = std::max(farthest, std::hypot((x - cx_px) / fx_px, (y - cy_px) / fy_px));
    }
  }
  monotonicRadius_ = RequireInvertibleOutToCorners(distortion, farthest);
}

CameraModel CameraModel::DefaultLaparoscope() {
  LensDistortion distortion;
  distortion.k1 = -0.28;  // barrel distortion of a wide-angle laparoscope optic
  distortion.k2 = 0.09;
  distortion.p1 = 5e-4;
  distortion.p2 = -3e-4;
  return CameraModel(720, 576, 515.0, 515.0, 362.0, 285.0, distortion);
}

CameraModel CameraModel::Scaled(int width_px, int height_px) const {
  const double sx = static_cast<double>(width_px) / width_px_;
  const double sy = static_cast<double>(height_px) / height_px_;
  return CameraModel(width_px, height_px, fx_px_ * sx, fy_px_ * sy, (cx_px_ + 0.5) * sx - 0.5,
                     (cy_px_ + 0.5) * sy - 0.5, distortion_);
}

std::optional<PixelPoint> CameraModel::Project(double x_mm, double y_mm, double z_mm) const {
  if (!(z_mm > 0.0)) return std::nullopt;
  const NormalisedPoint point{x_mm / z_mm, y_mm / z_mm};
  if (!(std::hypot(point.x, point.y) <= monotonicRadius_)) return std::nullopt;
  return Distort(point);
}

PixelPoint CameraModel::Distort(const NormalisedPoint& point) const {
  const LensDistortion& d = distortion_;
  const double x = point.x;
  const double y = point.y;
  const double r2 = x * x + y * y;
  const double radial = RadialFactor(d, r2);
  const double xd = x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y;
  return PixelPoint{fx_px_ * xd + cx_px_, fy_px_ * yd + cy_px_};
}

// Newton's method on distort(x, y) = (xd, yd), started at the distorted point. Its Jacobian
// is written out from the model; near the image it converges in four to six steps, where
// OpenCV's fixed-point iteration needs tens for the same digits.
std::optional<NormalisedPoint> CameraModel::Undistort(const PixelPoint& pixel) const {
  const LensDistortion& d = distortion_;
  const double xd = (pixel.x_px - cx_px_) / fx_px_;
  const double yd = (pixel.y_px - cy_px_) / fy_px_;
  double x = xd;
  double y = yd;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double r2 = x * x + y * y;
    const double radial = RadialFactor(d, r2);
    const double g = 2.0 * (d.k1 + r2 * (2.0 * d.k2 + 3.0 * r2 * d.k3));  // d radial / d r2, ×2
    const double ex = x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x) - xd;
    const double ey = y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y - yd;
    const double jxx = radial + g * x * x + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    const double jxy = g * x * y + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    const double jyy = radial + g * y * y + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    const double determinant = jxx * jyy - jxy * jxy;
    if (!(std::abs(determinant) > 1e-12)) return std::nullopt;
    const double dx = (jyy * ex - jxy * ey) / determinant;
    const double dy = (jxx * ey - jxy * ex) / determinant;
    x -= dx;
    y -= dy;
    if (std::abs(dx) + std::abs(dy) < 1e-15 * (1.0 + std::abs(x) + std::abs(y))) break;
  }
  const PixelPoint back = Distort(NormalisedPoint{x, y});
  if (!(std::abs(back.x_px - pixel.x_px) + std::abs(back.y_px - pixel.y_px) < 1e-8)) {
    return std::nullopt;
  }
  return NormalisedPoint{x, y};
}

PixelPoint CameraModel::UndistortedPixel(const NormalisedPoint& point) const {
  return PixelPoint{fx_px_ * point.x + cx_px_, fy_px_ * point.y + cy_px_};
}

}  // namespace emtrust
