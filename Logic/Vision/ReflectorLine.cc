#include "Vision/ReflectorLine.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

namespace emtrust {
namespace {

constexpr double kPi = 3.14159265358979323846;

void Fail(std::string* reason, const char* text) {
  if (reason != nullptr) *reason = text;
}

struct Statistics {
  double mean = 0.0;
  double sigma = 0.0;
};

// Copies every step-th column into `columns` (column-major), reading the image row by row so
// that memory is read in order, and returns the mean and sigma of the copied pixels.
Statistics TransposeSampledColumns(const std::uint8_t* pixels, int width, int height, int stride,
                                   int step, std::vector<std::uint8_t>& columns) {
  const int columnCount = (width + step - 1) / step;
  columns.resize(static_cast<std::size_t>(columnCount) * height);
  std::uint64_t sum = 0;
  std::uint64_t sumOfSquares = 0;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = pixels + static_cast<std::ptrdiff_t>(y) * stride;
    for (int c = 0; c < columnCount; ++c) {
      const std::uint8_t value = row[c * step];
      columns[static_cast<std::size_t>(c) * height + y] = value;
      sum += value;
      sumOfSquares += static_cast<std::uint64_t>(value) * value;
    }
  }
  const double count = static_cast<double>(columns.size());
  Statistics statistics;
  statistics.mean = static_cast<double>(sum) / count;
  const double variance =
      static_cast<double>(sumOfSquares) / count - statistics.mean * statistics.mean;
  statistics.sigma = std::sqrt(std::max(0.0, variance));
  return statistics;
}

// Centred running mean of 2h+1 samples; near the ends the window is cut to the samples there.
void SmoothProfile(const std::uint8_t* profile, int length, int h, std::vector<float>& out) {
  out.resize(static_cast<std::size_t>(length));
  int sum = 0;
  int lo = 0;
  int hi = -1;  // window [lo, hi]
  for (int y = 0; y < length; ++y) {
    const int wantHi = std::min(length - 1, y + h);
    const int wantLo = std::max(0, y - h);
    while (hi < wantHi) sum += profile[++hi];
    while (lo < wantLo) sum -= profile[lo++];
    out[static_cast<std::size_t>(y)] = static_cast<float>(sum) / static_cast<float>(hi - lo + 1);
  }
}

// The leading edge of the first echo of a smoothed profile: where it first rises to half way
// between the background and the echo's peak. The half-height point, unlike the threshold
// crossing, does not move with the echo's brightness, and a symmetric blur leaves it in place.
std::optional<double> LeadingEdge(const std::vector<float>& s, int top, double threshold,
                                  double background, int peakSearch) {
  const int length = static_cast<int>(s.size());
  int crossing = top;
  while (crossing < length && s[crossing] <= threshold) ++crossing;
  if (crossing >= length) return std::nullopt;
  const int searchEnd = std::min(length, crossing + peakSearch + 1);
  const float peak = *std::max_element(s.begin() + crossing, s.begin() + searchEnd);
  const double half = 0.5 * (background + peak);
  int c = crossing;  // first sample of the edge at or above half height
  if (s[c] >= half) {
    while (c > top && s[c - 1] >= half) --c;
  } else {
    while (s[c] < half) ++c;  // ends at the peak at the latest
  }
  if (c == top) return static_cast<double>(c);
  const double below = s[c - 1];
  const double above = s[c];
  return c - 1 + (half - below) / (above - below);
}

struct Line {
  double px = 0.0, py = 0.0;  // a point
  double dx = 1.0, dy = 0.0;  // unit direction
  double Distance(double x, double y) const { return std::abs((x - px) * dy - (y - py) * dx); }
};

int CountInliers(const Line& line, const std::vector<double>& xs, const std::vector<double>& ys,
                 double tolerance) {
  int count = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) count += line.Distance(xs[i], ys[i]) <= tolerance;
  return count;
}

// Best two-point hypothesis; a fixed seed makes the result a function of the image alone.
Line Ransac(const std::vector<double>& xs, const std::vector<double>& ys,
            const ReflectorLineOptions& options) {
  std::mt19937 random(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, xs.size() - 1);
  Line best;
  int bestCount = -1;
  for (int iteration = 0; iteration < options.ransacIterations; ++iteration) {
    const std::size_t a = pick(random);
    const std::size_t b = pick(random);
    const double dx = xs[b] - xs[a];
    const double dy = ys[b] - ys[a];
    const double norm = std::hypot(dx, dy);
    if (norm < 1e-9) continue;
    const Line line{xs[a], ys[a], dx / norm, dy / norm};
    const int count = CountInliers(line, xs, ys, options.inlierDistance_px);
    if (count > bestCount) {
      bestCount = count;
      best = line;
    }
  }
  return best;
}

void InlierRange(const Line& line, const std::vector<double>& xs, const std::vector<double>& ys,
                 double tolerance, ReflectorLine* result) {
  result->firstInlierX_px = std::numeric_limits<double>::infinity();
  result->lastInlierX_px = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (line.Distance(xs[i], ys[i]) > tolerance) continue;
    result->firstInlierX_px = std::min(result->firstInlierX_px, xs[i]);
    result->lastInlierX_px = std::max(result->lastInlierX_px, xs[i]);
  }
}

// Total least squares through the points within `tolerance` of `line`: the centroid and the
// principal axis of their scatter matrix.
Line RefitOnInliers(const Line& line, const std::vector<double>& xs, const std::vector<double>& ys,
                    double tolerance, int* inliers) {
  double sx = 0, sy = 0;
  int n = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (line.Distance(xs[i], ys[i]) > tolerance) continue;
    sx += xs[i];
    sy += ys[i];
    ++n;
  }
  *inliers = n;
  if (n < 2) return line;
  const double cx = sx / n;
  const double cy = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (line.Distance(xs[i], ys[i]) > tolerance) continue;
    sxx += (xs[i] - cx) * (xs[i] - cx);
    sxy += (xs[i] - cx) * (ys[i] - cy);
    syy += (ys[i] - cy) * (ys[i] - cy);
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // major axis of the scatter
  return Line{cx, cy, std::cos(angle), std::sin(angle)};
}

double RmsResidual(const Line& line, const std::vector<double>& xs, const std::vector<double>& ys,
                   double tolerance) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double d = line.Distance(xs[i], ys[i]);
    if (d > tolerance) continue;
    sum += d * d;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

bool ValidInput(const std::uint8_t* pixels, int width, int height, int stride,
                const ReflectorLineOptions& options, std::string* reason) {
  if (pixels == nullptr || width <= 0 || height <= 0 || stride < width) {
    Fail(reason, "invalid image: expected pixels, width > 0, height > 0 and stride >= width");
    return false;
  }
  if (options.columnStep_px < 1 || options.smoothingHalfWidth_px < 0 || options.peakSearch_px < 0 ||
      options.topMargin_px < 0 || options.ransacIterations < 1 || options.minimumInliers < 2) {
    Fail(reason,
         "invalid options: expected columnStep_px >= 1, smoothingHalfWidth_px, peakSearch_px, "
         "topMargin_px >= 0, ransacIterations >= 1 and minimumInliers >= 2");
    return false;
  }
  return true;
}

}  // namespace

std::optional<ReflectorLine> DetectReflectorLine(const std::uint8_t* pixels, int width, int height,
                                                 int stride, const ReflectorLineOptions& options,
                                                 std::string* reason) {
  ReflectorLineWorkspace workspace;
  return DetectReflectorLine(pixels, width, height, stride, options, reason, workspace);
}

std::optional<ReflectorLine> DetectReflectorLine(const std::uint8_t* pixels, int width, int height,
                                                 int stride, const ReflectorLineOptions& options,
                                                 std::string* reason,
                                                 ReflectorLineWorkspace& workspace) {
  if (!ValidInput(pixels, width, height, stride, options, reason)) return std::nullopt;
  const int step = options.columnStep_px;
  const Statistics statistics =
      TransposeSampledColumns(pixels, width, height, stride, step, workspace.columns);
  const double threshold = std::max(options.minimumThreshold,
                                    statistics.mean + options.thresholdSigmas * statistics.sigma);
  std::vector<double>& xs = workspace.candidateX_px;
  std::vector<double>& ys = workspace.candidateY_px;
  xs.clear();
  ys.clear();
  const int columnCount = (width + step - 1) / step;
  for (int c = 0; c < columnCount; ++c) {
    SmoothProfile(&workspace.columns[static_cast<std::size_t>(c) * height], height,
                  options.smoothingHalfWidth_px, workspace.smoothed);
    const std::optional<double> edge =
        LeadingEdge(workspace.smoothed, options.topMargin_px, threshold, statistics.mean,
                    options.peakSearch_px);
    if (!edge) continue;
    xs.push_back(static_cast<double>(c * step));
    ys.push_back(*edge);
  }
  if (xs.empty()) {
    Fail(reason, "no bright pixels: no column rises above the echo threshold");
    return std::nullopt;
  }
  if (static_cast<int>(xs.size()) < options.minimumInliers) {
    Fail(reason, "too few inliers: fewer bright columns than minimumInliers");
    return std::nullopt;
  }
  Line line = Ransac(xs, ys, options);
  int inliers = 0;
  for (int pass = 0; pass < 2; ++pass) {  // the second pass gathers inliers of the better line
    line = RefitOnInliers(line, xs, ys, options.inlierDistance_px, &inliers);
  }
  if (inliers < options.minimumInliers) {
    Fail(reason, "too few inliers: no line through minimumInliers of the bright columns");
    return std::nullopt;
  }
  if (line.dx < 0) {
    line.dx = -line.dx;
    line.dy = -line.dy;
  }
  if (std::atan2(std::abs(line.dy), line.dx) > options.maximumAngle_deg * kPi / 180.0) {
    Fail(reason, "line too steep: its angle to the image rows exceeds maximumAngle_deg");
    return std::nullopt;
  }
  ReflectorLine result;
  result.pointX_px = line.px;
  result.pointY_px = line.py;
  result.directionX = line.dx;
  result.directionY = line.dy;
  result.depthAtCentre_px = line.py + (0.5 * (width - 1) - line.px) * line.dy / line.dx;
  result.inliers = inliers;
  result.rmsResidual_px = RmsResidual(line, xs, ys, options.inlierDistance_px);
  InlierRange(line, xs, ys, options.inlierDistance_px, &result);
  return result;
}

}  // namespace emtrust
