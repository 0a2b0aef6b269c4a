#include "Vision/MarkerSegmenter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The square of the search in distorted pixels, around the prediction's distorted position,
// and the lens' local scale there (distorted pixels per undistorted pixel, the larger of the
// four axis directions), by which the expected sizes shrink or grow.
struct SearchSquare {
  cv::Rect box;  // empty when the prediction is not in the frame
  PixelPoint centre;
  double scale = 1.0;
};

SearchSquare SearchSquareAt(const CameraModel& camera, const PixelPoint& predicted,
                            double halfSize_px) {
  SearchSquare square;
  const NormalisedPoint ray{(predicted.x_px - camera.cx_px()) / camera.fx_px(),
                            (predicted.y_px - camera.cy_px()) / camera.fy_px()};
  square.centre = camera.Distort(ray);
  const PixelPoint& c = square.centre;
  if (!(c.x_px >= -0.5 && c.x_px <= camera.width_px() - 0.5 && c.y_px >= -0.5 &&
        c.y_px <= camera.height_px() - 0.5)) {
    return square;
  }
  square.scale = 0.0;
  const double step_px = std::max(1.0, halfSize_px);
  for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
    const PixelPoint p = camera.Distort(NormalisedPoint{ray.x + dx * step_px / camera.fx_px(),
                                                        ray.y + dy * step_px / camera.fy_px()});
    square.scale = std::max(square.scale, std::hypot(p.x_px - c.x_px, p.y_px - c.y_px) / step_px);
  }
  const double half_px = halfSize_px * square.scale + 2.0;
  const int u0 = std::max(0, static_cast<int>(std::floor(c.x_px - half_px)));
  const int v0 = std::max(0, static_cast<int>(std::floor(c.y_px - half_px)));
  const int u1 = std::min(camera.width_px() - 1, static_cast<int>(std::ceil(c.x_px + half_px)));
  const int v1 = std::min(camera.height_px() - 1, static_cast<int>(std::ceil(c.y_px + half_px)));
  square.box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  return square;
}

struct OutlineFit {
  bool ok = false;
  PixelPoint centre;
  double radius_px = 0.0;
  double residual_px = 0.0;
  int points = 0;
};

// The outline of component `label` (inside `box`, not touching its border) to sub-pixel
// precision, as unit rays: between each of its pixels and each 4-neighbour outside it, the
// point where the grey values, interpolated linearly, cross the threshold.
void CollectOutline(const CameraModel& camera, const cv::Mat& grey, const cv::Mat& labels,
                    const cv::Rect& box, const cv::Rect& component, int label, double threshold,
                    std::vector<Eigen::Vector3d>* rays) {
  rays->clear();
  const int neighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int v = component.y; v < component.y + component.height; ++v) {
    for (int u = component.x; u < component.x + component.width; ++u) {
      if (labels.at<int>(v, u) != label) continue;
      const double inside = grey.at<std::uint8_t>(v, u);
      for (const auto& n : neighbours) {
        const int nu = u + n[0], nv = v + n[1];
        if (labels.at<int>(nv, nu) == label) continue;
        const double outside = grey.at<std::uint8_t>(nv, nu);
        const double s = (inside - threshold) / (inside - outside);
        const std::optional<NormalisedPoint> ray =
            camera.Undistort(PixelPoint{box.x + u + s * n[0], box.y + v + s * n[1]});
        if (ray) rays->push_back(Eigen::Vector3d(ray->x, ray->y, 1.0).normalized());
      }
    }
  }
}

// The cone tangent to a sphere holds the rays u with u · c = cos α (c the unit ray to the
// centre): linear in w = c / cos α, fitted by least squares over the outline's rays.
OutlineFit FitCone(const CameraModel& camera, double focal_px,
                   const std::vector<Eigen::Vector3d>& rays) {
  OutlineFit fit;
  fit.points = static_cast<int>(rays.size());
  if (rays.size() < 8) return fit;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& u : rays) {
    normal += u * u.transpose();
    right += u;
  }
  const Eigen::Vector3d w = normal.ldlt().solve(right);
  const double norm = w.norm();
  if (!(norm > 1.0) || !(w.z() > 0.0)) return fit;
  const Eigen::Vector3d c = w / norm;
  const double angle_rad = std::acos(1.0 / norm);
  // Angles to pixels at the centre: d(f tan θ)/dθ = f / cos² θ.
  const double pixelsPerRadian = focal_px / (c.z() * c.z());
  double squares = 0.0;
  for (const Eigen::Vector3d& u : rays) {
    const double off = std::acos(std::clamp(u.dot(c), -1.0, 1.0)) - angle_rad;
    squares += off * off;
  }
  fit.ok = true;
  fit.centre = camera.UndistortedPixel(NormalisedPoint{c.x() / c.z(), c.y() / c.z()});
  fit.radius_px = focal_px * std::tan(angle_rad);
  fit.residual_px = pixelsPerRadian * std::sqrt(squares / static_cast<double>(rays.size()));
  return fit;
}

}  // namespace

double MarkerRadius_px(const CameraModel& camera, const Eigen::Vector3d& centre_mm,
                       double diameter_mm) {
  const double distance_mm = centre_mm.norm();
  const double radius_mm = 0.5 * diameter_mm;
  if (!(centre_mm.z() > 0.0) || !(distance_mm > radius_mm)) return 0.0;
  const double focal_px = 0.5 * (camera.fx_px() + camera.fy_px());
  return focal_px * radius_mm /
         std::sqrt(distance_mm * distance_mm - radius_mm * radius_mm);  // f̂ tan α
}

const char* MarkerStatusName(MarkerStatus status) {
  switch (status) {
    case MarkerStatus::kFound:
      return "found";
    case MarkerStatus::kOutOfView:
      return "out of view";
    case MarkerStatus::kPartial:
      return "partial or occluded";
    case MarkerStatus::kNonePlausible:
      return "none plausible";
  }
  return "?";
}

MarkerSegmenter::MarkerSegmenter(const CameraModel& camera)
    : camera_(camera),
      focal_px_(0.5 * (camera.fx_px() + camera.fy_px())),
      grey_(camera.height_px(), camera.width_px(), CV_8U, cv::Scalar(0)),
      mask_(camera.height_px(), camera.width_px(), CV_8U, cv::Scalar(0)),
      labels_(camera.height_px(), camera.width_px(), CV_32S, cv::Scalar(0)) {
  rays_.reserve(4096);
}

void MarkerSegmenter::DarkestChannel(const Rgb8Image& frame, const cv::Rect& box) {
  for (int v = box.y; v < box.y + box.height; ++v) {
    const std::uint8_t* in = frame.Row(v) + 3 * box.x;
    std::uint8_t* out = grey_.ptr<std::uint8_t>(v) + box.x;
    for (int u = 0; u < box.width; ++u, in += 3) *out++ = std::min({in[0], in[1], in[2]});
  }
}

const MarkerDetection& MarkerSegmenter::Find(const Rgb8Image& frame, const PixelPoint& predicted,
                                             double expectedRadius_px,
                                             const MarkerSearchOptions& options) {
  if (frame.width != camera_.width_px() || frame.height != camera_.height_px()) {
    throw InputError("laparoscope frame", "size",
                     std::to_string(camera_.width_px()) + " x " +
                         std::to_string(camera_.height_px()) + " (the camera's)",
                     std::to_string(frame.width) + " x " + std::to_string(frame.height));
  }
  result_ = MarkerDetection{};
  const SearchSquare square =
      SearchSquareAt(camera_, predicted, 1.5 * expectedRadius_px + options.searchRadius_px);
  if (square.box.empty()) {
    result_.status = MarkerStatus::kOutOfView;
    return result_;
  }
  const cv::Rect& box = square.box;
  DarkestChannel(frame, box);
  const cv::Mat grey = grey_(box);
  cv::Mat mask = mask_(box);
  cv::Mat labels = labels_(box);
  double threshold = cv::threshold(grey, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  if (threshold < options.minimumBrightness) {
    threshold = options.minimumBrightness;
    cv::threshold(grey, mask, threshold, 255, cv::THRESH_BINARY);
  }
  const int count = cv::connectedComponentsWithStats(mask, labels, stats_, centroids_, 8, CV_32S);
  const double expectedArea_px = M_PI * std::pow(expectedRadius_px * square.scale, 2);
  const double reach_px = (options.searchRadius_px + expectedRadius_px) * square.scale;
  double foundDistance_px = kInfinity, partialDistance_px = kInfinity;
  for (int k = 1; k < count; ++k) {
    const int* stat = stats_.ptr<int>(k);
    const cv::Rect component(stat[cv::CC_STAT_LEFT], stat[cv::CC_STAT_TOP], stat[cv::CC_STAT_WIDTH],
                             stat[cv::CC_STAT_HEIGHT]);
    const int area_px = stat[cv::CC_STAT_AREA];
    if (area_px < expectedArea_px / options.areaFactor ||
        area_px > expectedArea_px * options.areaFactor) {
      continue;
    }
    const bool touchesBox = component.x == 0 || component.y == 0 || component.br().x == box.width ||
                            component.br().y == box.height;
    const bool touchesFrame = box.x + component.x == 0 || box.y + component.y == 0 ||
                              box.x + component.br().x == frame.width ||
                              box.y + component.br().y == frame.height;
    if (touchesBox && !touchesFrame) continue;  // part of something larger than the search
    const double* centroid = centroids_.ptr<double>(k);
    const double distance_px = std::hypot(box.x + centroid[0] - square.centre.x_px,
                                          box.y + centroid[1] - square.centre.y_px);
    if (distance_px > reach_px) continue;
    OutlineFit fit;
    if (!touchesFrame) {
      CollectOutline(camera_, grey, labels, box, component, k, threshold, &rays_);
      fit = FitCone(camera_, focal_px_, rays_);
    }
    const bool round = fit.ok && fit.residual_px <= options.maximumOutlineResidual_px &&
                       fit.radius_px <= expectedRadius_px * options.radiusFactor &&
                       fit.radius_px >= expectedRadius_px / options.radiusFactor &&
                       std::hypot(fit.centre.x_px - predicted.x_px,
                                  fit.centre.y_px - predicted.y_px) <= options.searchRadius_px;
    // The nearest round blob is the marker; failing any, the nearest other one says why.
    if (round ? distance_px >= foundDistance_px
              : foundDistance_px < kInfinity || distance_px >= partialDistance_px) {
      continue;
    }
    (round ? foundDistance_px : partialDistance_px) = distance_px;
    result_ = MarkerDetection{round ? MarkerStatus::kFound : MarkerStatus::kPartial, fit.centre,
                              fit.radius_px, fit.residual_px, area_px, fit.points};
  }
  return result_;
}

}  // namespace emtrust
