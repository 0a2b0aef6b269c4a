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

// Otsu's threshold of the search square, but no lower than the markers' brightness: without a
// marker, Otsu's would split the tissue. The mask holds the pixels above it.
double ThresholdSquare(const cv::Mat& grey, cv::Mat& mask, double minimumBrightness) {
  const double otsu = cv::threshold(grey, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  if (otsu >= minimumBrightness) return otsu;
  cv::threshold(grey, mask, minimumBrightness, 255, cv::THRESH_BINARY);
  return minimumBrightness;
}

// What one search looks at, for judging its blobs.
struct Search {
  const CameraModel& camera;
  double focal_px;
  const SearchSquare& square;
  cv::Size frame;
  const cv::Mat& grey;    // the square's
  const cv::Mat& labels;  // the square's
  double threshold;
  PixelPoint predicted;
  double expectedRadius_px;
  const MarkerSearchOptions& options;
};

// A blob near the prediction with a marker's area; `round` when its outline is the whole disc.
struct Blob {
  bool candidate = false;
  bool round = false;
  double distance_px = 0.0;  // of its centroid from the prediction, distorted pixels
  int area_px = 0;
  OutlineFit fit;
};

Blob JudgeBlob(const Search& search, const int* stats, const double* centroid, int label,
               std::vector<Eigen::Vector3d>* rays) {
  const cv::Rect box = search.square.box;
  const cv::Rect component(stats[cv::CC_STAT_LEFT], stats[cv::CC_STAT_TOP],
                           stats[cv::CC_STAT_WIDTH], stats[cv::CC_STAT_HEIGHT]);
  Blob blob;
  blob.area_px = stats[cv::CC_STAT_AREA];
  const double expectedArea_px = M_PI * std::pow(search.expectedRadius_px * search.square.scale, 2);
  if (blob.area_px < expectedArea_px / search.options.areaFactor ||
      blob.area_px > expectedArea_px * search.options.areaFactor) {
    return blob;
  }
  const bool touchesBox = component.x == 0 || component.y == 0 || component.br().x == box.width ||
                          component.br().y == box.height;
  const bool touchesFrame = box.x + component.x == 0 || box.y + component.y == 0 ||
                            box.x + component.br().x == search.frame.width ||
                            box.y + component.br().y == search.frame.height;
  if (touchesBox && !touchesFrame) return blob;  // part of something larger than the search
  blob.distance_px = std::hypot(box.x + centroid[0] - search.square.centre.x_px,
                                box.y + centroid[1] - search.square.centre.y_px);
  const double reach_px =
      (search.options.searchRadius_px + search.expectedRadius_px) * search.square.scale;
  blob.candidate = blob.distance_px <= reach_px;
  if (!blob.candidate || touchesFrame) return blob;  // cut by the image border: not round
  CollectOutline(search.camera, search.grey, search.labels, box, component, label, search.threshold,
                 rays);
  blob.fit = FitCone(search.camera, search.focal_px, *rays);
  const OutlineFit& fit = blob.fit;
  const double radiusFactor = search.options.radiusFactor;
  blob.round =
      fit.ok && fit.residual_px <= search.options.maximumOutlineResidual_px &&
      fit.radius_px <= search.expectedRadius_px * radiusFactor &&
      fit.radius_px >= search.expectedRadius_px / radiusFactor &&
      std::hypot(fit.centre.x_px - search.predicted.x_px,
                 fit.centre.y_px - search.predicted.y_px) <= search.options.searchRadius_px;
  return blob;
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

void MarkerSegmenter::DarkestChannel(const Rgb8View& frame, const cv::Rect& box) {
  for (int v = box.y; v < box.y + box.height; ++v) {
    const std::uint8_t* in = frame.Row(v) + 3 * box.x;
    std::uint8_t* out = grey_.ptr<std::uint8_t>(v) + box.x;
    for (int u = 0; u < box.width; ++u, in += 3) *out++ = std::min({in[0], in[1], in[2]});
  }
}

const MarkerDetection& MarkerSegmenter::Find(const Rgb8View& frame, const PixelPoint& predicted,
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
  DarkestChannel(frame, square.box);
  const cv::Mat grey = grey_(square.box);
  cv::Mat mask = mask_(square.box);
  cv::Mat labels = labels_(square.box);
  const double threshold = ThresholdSquare(grey, mask, options.minimumBrightness);
  const int count = cv::connectedComponentsWithStats(mask, labels, stats_, centroids_, 8, CV_32S);
  const Search search{camera_,
                      focal_px_,
                      square,
                      cv::Size(frame.width, frame.height),
                      grey,
                      labels,
                      threshold,
                      predicted,
                      expectedRadius_px,
                      options};
  // The nearest round blob is the marker; failing any, the nearest other candidate says why.
  double foundDistance_px = kInfinity, partialDistance_px = kInfinity;
  for (int k = 1; k < count; ++k) {
    const Blob blob = JudgeBlob(search, stats_.ptr<int>(k), centroids_.ptr<double>(k), k, &rays_);
    if (!blob.candidate) continue;
    double& nearest_px = blob.round ? foundDistance_px : partialDistance_px;
    if (blob.distance_px >= nearest_px || (!blob.round && foundDistance_px < kInfinity)) continue;
    nearest_px = blob.distance_px;
    result_ = MarkerDetection{blob.round ? MarkerStatus::kFound : MarkerStatus::kPartial,
                              blob.fit.centre,
                              blob.fit.radius_px,
                              blob.fit.residual_px,
                              blob.area_px,
                              blob.fit.points};
  }
  return result_;
}

}  // namespace emtrust
