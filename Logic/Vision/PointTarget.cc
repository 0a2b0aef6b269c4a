#include "Vision/PointTarget.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace emtrust {
namespace {

struct Window {
  int x0, y0, x1, y1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// Summed-area table with a zero first row and column: entry (x + 1, y + 1) holds the sum of the
// window's pixels up to and including (x, y).
void BuildIntegral(const std::uint8_t* pixels, int stride, const Window& w,
                   std::vector<std::uint32_t>& integral) {
  const int columns = w.width() + 1;
  integral.assign(static_cast<std::size_t>(columns) * (w.height() + 1), 0);
  for (int y = 0; y < w.height(); ++y) {
    const std::uint8_t* row = pixels + static_cast<std::ptrdiff_t>(w.y0 + y) * stride + w.x0;
    std::uint32_t rowSum = 0;
    for (int x = 0; x < w.width(); ++x) {
      rowSum += row[x];
      integral[static_cast<std::size_t>(y + 1) * columns + x + 1] =
          integral[static_cast<std::size_t>(y) * columns + x + 1] + rowSum;
    }
  }
}

// Mean of the box of half-width r around window pixel (x, y), clipped to the window.
double BoxMean(const std::vector<std::uint32_t>& integral, const Window& w, int x, int y, int r,
               double* area) {
  const int columns = w.width() + 1;
  const int xa = std::max(0, x - r), xb = std::min(w.width() - 1, x + r);
  const int ya = std::max(0, y - r), yb = std::min(w.height() - 1, y + r);
  const auto at = [&](int col, int row) {
    return static_cast<double>(integral[static_cast<std::size_t>(row) * columns + col]);
  };
  *area = static_cast<double>(xb - xa + 1) * (yb - ya + 1);
  return (at(xb + 1, yb + 1) - at(xa, yb + 1) - at(xb + 1, ya) + at(xa, ya)) / *area;
}

// Spot mean minus the mean of the surround box without the spot box.
double Contrast(const std::vector<std::uint32_t>& integral, const Window& w, int x, int y,
                const PointTargetOptions& options) {
  double spotArea = 0.0, surroundArea = 0.0;
  const double spot = BoxMean(integral, w, x, y, options.spotRadius_px, &spotArea);
  const double all = BoxMean(integral, w, x, y, options.surroundRadius_px, &surroundArea);
  const double ring =
      (all * surroundArea - spot * spotArea) / std::max(1.0, surroundArea - spotArea);
  return spot - ring;
}

}  // namespace

std::optional<PointTarget> DetectPointTarget(const std::uint8_t* pixels, int width, int height,
                                             int stride, double centreX_px, double centreY_px,
                                             double searchRadius_px,
                                             const PointTargetOptions& options, std::string* reason,
                                             PointTargetWorkspace& workspace) {
  const int margin = options.surroundRadius_px;
  const Window w{
      std::max(0, static_cast<int>(std::floor(centreX_px - searchRadius_px)) - margin),
      std::max(0, static_cast<int>(std::floor(centreY_px - searchRadius_px)) - margin),
      std::min(width - 1, static_cast<int>(std::ceil(centreX_px + searchRadius_px)) + margin),
      std::min(height - 1, static_cast<int>(std::ceil(centreY_px + searchRadius_px)) + margin)};
  if (w.x1 - w.x0 < 2 * margin || w.y1 - w.y0 < 2 * margin) {
    if (reason != nullptr) *reason = "search window outside the image";
    return std::nullopt;
  }
  BuildIntegral(pixels, stride, w, workspace.integral);
  double best = -1e300;
  int bestX = 0, bestY = 0;
  for (int y = margin; y < w.height() - margin; ++y) {
    for (int x = margin; x < w.width() - margin; ++x) {
      const double c = Contrast(workspace.integral, w, x, y, options);
      if (c > best) {
        best = c;
        bestX = x;
        bestY = y;
      }
    }
  }
  if (best < options.minimumContrast) {
    if (reason != nullptr) *reason = "no spot: nothing in the window stands out by minimumContrast";
    return std::nullopt;
  }
  // Centroid of the brightness above the surround level within the spot's neighbourhood.
  double area = 0.0;
  const double surround =
      BoxMean(workspace.integral, w, bestX, bestY, options.surroundRadius_px, &area);
  double sum = 0.0, sumX = 0.0, sumY = 0.0;
  const int r = 2 * options.spotRadius_px;
  for (int y = std::max(0, bestY - r); y <= std::min(w.height() - 1, bestY + r); ++y) {
    const std::uint8_t* row = pixels + static_cast<std::ptrdiff_t>(w.y0 + y) * stride + w.x0;
    for (int x = std::max(0, bestX - r); x <= std::min(w.width() - 1, bestX + r); ++x) {
      const double excess = row[x] - surround;
      if (excess <= 0.0) continue;
      sum += excess;
      sumX += excess * x;
      sumY += excess * y;
    }
  }
  PointTarget target;
  target.x_px = w.x0 + (sum > 0 ? sumX / sum : bestX);
  target.y_px = w.y0 + (sum > 0 ? sumY / sum : bestY);
  target.contrast = best;
  return target;
}

}  // namespace emtrust
