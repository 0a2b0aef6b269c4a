#pragma once

#include <optional>

namespace emtrust {

// A pixel position in a camera image: OpenCV's convention, x to the right, y down, pixel (0, 0)
// centred at (0, 0).
struct PixelPoint {
  double x_px = 0.0;
  double y_px = 0.0;
};

// A point on the undistorted normalised image plane z = 1 of the Camera frame: the ray through
// the camera centre and (x, y, 1).
struct NormalisedPoint {
  double x = 0.0;
  double y = 0.0;
};

// OpenCV's five-coefficient lens distortion (Brown–Conrady): radial k1, k2, k3, tangential
// p1, p2, in OpenCV's order (k1, k2, p1, p2, k3).
struct LensDistortion {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
};

// A pinhole camera with lens distortion in OpenCV's model (cv::projectPoints,
// cv::undistortPoints): a point (X, Y, Z) in the Camera frame (OpenCV camera axes: x right,
// y down, z along the viewing direction, millimetres) goes to x' = X/Z, y' = Y/Z, is distorted,
// and then mapped to pixels by fx, fy, cx, cy. Plain C++: includes nothing heavy, so any file
// may use it; the results agree with OpenCV's to ~1e-9 px (tested against OpenCV).
class CameraModel {
 public:
  // Throws InputError naming the first parameter that is not finite, a size or focal length
  // that is not positive, or a distortion that cannot be inverted inside the image (the
  // distorted radius must grow with the undistorted one out to the image's corners).
  CameraModel(int width_px, int height_px, double fx_px, double fy_px, double cx_px, double cy_px,
              const LensDistortion& distortion = {});

  // A PAL laparoscope camera (720 × 576, ~70° horizontal field of view) with moderate barrel
  // distortion: the simulator's default.
  static CameraModel DefaultLaparoscope();

  // The same camera and lens for an image resampled to width × height (as cv::resize does):
  // focal lengths scale with the size, and the principal point keeps its place relative to the
  // pixel areas, cx' = (cx + 0.5) · sx − 0.5. Distortion acts on normalised coordinates and
  // stays as it is.
  CameraModel Scaled(int width_px, int height_px) const;

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  double fx_px() const { return fx_px_; }
  double fy_px() const { return fy_px_; }
  double cx_px() const { return cx_px_; }
  double cy_px() const { return cy_px_; }
  const LensDistortion& distortion() const { return distortion_; }

  // The distorted pixel of a point in Camera coordinates (mm); nullopt for a point not in front
  // of the camera (Z ≤ 0), which has no image, or so far to the side that the lens model has
  // folded over (beyond the radius where the distorted radius stops growing, or 168°).
  std::optional<PixelPoint> Project(double x_mm, double y_mm, double z_mm) const;

  // The distorted pixel of a normalised (undistorted) point.
  PixelPoint Distort(const NormalisedPoint& point) const;

  // The normalised ray of a distorted pixel, by Newton's method on the distortion to ~1e-14;
  // nullopt when it does not converge (far outside the image, where the model folds over).
  std::optional<NormalisedPoint> Undistort(const PixelPoint& pixel) const;

  // Pixel of a normalised point without distortion: where it appears in the undistorted image
  // (cv::undistort with the same camera matrix), the image line detectors work on.
  PixelPoint UndistortedPixel(const NormalisedPoint& point) const;

 private:
  int width_px_;
  int height_px_;
  double fx_px_;
  double fy_px_;
  double cx_px_;
  double cy_px_;
  LensDistortion distortion_;
  double monotonicRadius_ = 0.0;  // normalised
};

}  // namespace emtrust
