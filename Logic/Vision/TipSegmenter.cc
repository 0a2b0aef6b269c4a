#include "Vision/TipSegmenter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "Core/Geometry/InputError.h"
#include "Vision/ImageBufferMat.h"

namespace emtrust {

namespace {

// A rows × cols matrix over `storage`, which grows when too small and is otherwise reused: a
// cv::Mat allocates anew whenever the size changes, and the strip's size changes every frame.
cv::Mat ReusedMat(std::vector<unsigned char>* storage, int rows, int cols, int type) {
  const std::size_t bytes = std::size_t(rows) * std::size_t(cols) * CV_ELEM_SIZE(type);
  if (storage->size() < bytes) storage->resize(bytes);
  return cv::Mat(rows, cols, type, storage->data());
}

// A Hough segment's end points are single edge pixels, so its direction is off by up to a pixel
// over its length (~0.5° for the 100 px pieces a tip edge breaks into). The edge pixels within
// 1.5 px of it, one column (or row) at a time along its major axis, are fitted by total least
// squares, and the end points moved onto that line.
ImageSegment Refined(const cv::Mat& edges, const cv::Vec4i& line) {
  const bool alongX = std::abs(line[2] - line[0]) >= std::abs(line[3] - line[1]);
  const int major0 = alongX ? line[0] : line[1], major1 = alongX ? line[2] : line[3];
  const int minor0 = alongX ? line[1] : line[0], minor1 = alongX ? line[3] : line[2];
  const int majorLimit = alongX ? edges.cols : edges.rows;
  const int minorLimit = alongX ? edges.rows : edges.cols;
  const int step = major1 >= major0 ? 1 : -1;
  const double slope = major1 == major0 ? 0.0 : double(minor1 - minor0) / (major1 - major0);
  double n = 0.0, sa = 0.0, sb = 0.0, saa = 0.0, sab = 0.0, sbb = 0.0;
  for (int a = major0; a != major1 + step; a += step) {
    if (a < 0 || a >= majorLimit) continue;
    const double centre = minor0 + slope * (a - major0);
    for (int b = int(std::ceil(centre - 1.5)); b <= int(std::floor(centre + 1.5)); ++b) {
      if (b < 0 || b >= minorLimit) continue;
      if ((alongX ? edges.at<unsigned char>(b, a) : edges.at<unsigned char>(a, b)) == 0) continue;
      n += 1.0;
      sa += a;
      sb += b;
      saa += double(a) * a;
      sab += double(a) * b;
      sbb += double(b) * b;
    }
  }
  auto point = [&](double a, double b) { return alongX ? PixelPoint{a, b} : PixelPoint{b, a}; };
  if (n < 2.0) return ImageSegment{point(major0, minor0), point(major1, minor1)};
  const double ma = sa / n, mb = sb / n;
  const double caa = saa / n - ma * ma, cab = sab / n - ma * mb, cbb = sbb / n - mb * mb;
  // Principal direction of the pixels' covariance.
  const double angle_rad = 0.5 * std::atan2(2.0 * cab, caa - cbb);
  const double da = std::cos(angle_rad), db = std::sin(angle_rad);
  auto onFit = [&](double a, double b) {
    const double along = (a - ma) * da + (b - mb) * db;
    return point(ma + along * da, mb + along * db);
  };
  return ImageSegment{onFit(major0, minor0), onFit(major1, minor1)};
}

}  // namespace

TipSegmenter::TipSegmenter(const CameraModel& camera) : camera_(camera) {}

// The lens model of CameraModel::Distort in float, stepping along each strip row in normalised
// coordinates (the undistorted pixel is affine in s and t).
cv::Rect TipSegmenter::MapStrip(const PixelStrip& strip) {
  map_ = ReusedMat(&mapStorage_, strip.width_px, strip.length_px, CV_32FC2);
  const LensDistortion& d = camera_.distortion();
  const float k1 = float(d.k1), k2 = float(d.k2), k3 = float(d.k3);
  const float p1 = float(d.p1), p2 = float(d.p2);
  const float fx = float(camera_.fx_px()), fy = float(camera_.fy_px());
  const float cx = float(camera_.cx_px()), cy = float(camera_.cy_px());
  const float stepX = float(strip.stepX / camera_.fx_px());
  const float stepY = float(strip.stepY / camera_.fy_px());
  for (int t = 0; t < strip.width_px; ++t) {
    const PixelPoint start = strip.At(0.0, t);
    const float x0 = float((start.x_px - camera_.cx_px()) / camera_.fx_px());
    const float y0 = float((start.y_px - camera_.cy_px()) / camera_.fy_px());
    cv::Vec2f* row = map_.ptr<cv::Vec2f>(t);
    for (int s = 0; s < strip.length_px; ++s) {
      const float x = x0 + float(s) * stepX, y = y0 + float(s) * stepY;
      const float r2 = x * x + y * y;
      const float radial = 1.0f + r2 * (k1 + r2 * (k2 + r2 * k3));
      const float xd = x * radial + 2.0f * p1 * x * y + p2 * (r2 + 2.0f * x * x);
      const float yd = y * radial + p1 * (r2 + 2.0f * y * y) + 2.0f * p2 * x * y;
      row[s] = cv::Vec2f(fx * xd + cx, fy * yd + cy);
    }
  }
  // The lens model is one-to-one over the image (CameraModel checks it), so the strip's
  // source reaches farthest on the source of the strip's border: only that is searched.
  float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
  auto include = [&](int t, int s) {
    const cv::Vec2f& p = map_.at<cv::Vec2f>(t, s);
    minX = std::min(minX, p[0]);
    maxX = std::max(maxX, p[0]);
    minY = std::min(minY, p[1]);
    maxY = std::max(maxY, p[1]);
  };
  for (int s = 0; s < strip.length_px; ++s) {
    include(0, s);
    include(strip.width_px - 1, s);
  }
  for (int t = 0; t < strip.width_px; ++t) {
    include(t, 0);
    include(t, strip.length_px - 1);
  }
  // One pixel more on each side for the bilinear neighbours.
  const cv::Rect box(cv::Point(int(std::floor(minX)) - 1, int(std::floor(minY)) - 1),
                     cv::Point(int(std::ceil(maxX)) + 2, int(std::ceil(maxY)) + 2));
  return box & cv::Rect(0, 0, camera_.width_px(), camera_.height_px());
}

void TipSegmenter::Segment(const Rgb8View& frame, const PixelStrip& strip,
                           const SegmentationOptions& options,
                           std::vector<ImageSegment>* segments) {
  segments->clear();
  if (frame.width != camera_.width_px() || frame.height != camera_.height_px()) {
    throw InputError("tip segmentation", "frame size",
                     std::to_string(camera_.width_px()) + " x " +
                         std::to_string(camera_.height_px()) + " (the calibrated camera's)",
                     std::to_string(frame.width) + " x " + std::to_string(frame.height));
  }
  if (strip.empty()) return;
  const cv::Rect box = MapStrip(strip);
  if (box.empty()) return;
  map_ -= cv::Scalar(box.x, box.y);
  source_ = ReusedMat(&sourceStorage_, box.height, box.width, CV_8UC1);
  cv::cvtColor(AsMat(frame)(box), source_, cv::COLOR_RGB2GRAY);
  // Replicated borders: where the strip reaches beyond the lens's picture, a black fill would
  // add a strong edge of its own.
  grey_ = ReusedMat(&greyStorage_, strip.width_px, strip.length_px, CV_8UC1);
  cv::remap(source_, grey_, map_, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  edges_ = ReusedMat(&edgeStorage_, strip.width_px, strip.length_px, CV_8UC1);
  cv::Canny(grey_, edges_, options.cannyLow, options.cannyHigh, options.cannyAperture, true);
  cv::HoughLinesP(edges_, lines_, options.houghRho_px, options.houghTheta_deg * CV_PI / 180.0,
                  options.houghVotes, options.minSegmentLength_px, options.maxSegmentGap_px);
  for (const cv::Vec4i& line : lines_) {
    const ImageSegment s = Refined(edges_, line);
    segments->push_back(
        ImageSegment{strip.At(s.first.x_px, s.first.y_px), strip.At(s.second.x_px, s.second.y_px)});
  }
}

}  // namespace emtrust
