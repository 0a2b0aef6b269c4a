#include "Report/DistrustPlot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "Vision/BScanOverlay.h"

namespace emtrust {
namespace {

const cv::Scalar kDistrustColour(190, 90, 0);  // BGR
const cv::Scalar kErrorColour(0, 130, 255);
const cv::Scalar kThresholdColour(40, 40, 220);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kSecondColour(160, 150, 150);  // δ, grey, when the tip's distrust leads

// The state's colour as the overlay outlines it (BGR for OpenCV).
cv::Scalar StateColour(TrustState state) {
  const OutlineStyle style = OutlineStyleOf(state);
  return {double(style.blue), double(style.green), double(style.red)};
}

bool TipLeads(const DistrustPlotLimits& limits) { return limits.tipThreshold_mm > 0.0; }

// The plot area and its value ranges: the left axis is the distrust that sets the state (δ, or
// the tip's own in mm), δ's own top when the tip leads sets its threshold on the same row.
struct Axes {
  cv::Rect area{90, 50, 1420, 470};
  double t0_s = 0.0, t1_s = 1.0;
  double maxDistrust = 1.0, maxError_mm = 1.0;
  double maxDelta = 1.0;
  int X(double t_s) const {
    return area.x + int(std::lround((t_s - t0_s) / (t1_s - t0_s) * area.width));
  }
  int Y(double value, double top) const {
    const double f = std::clamp(value / top, 0.0, 1.0);
    return area.y + area.height - int(std::lround(f * area.height));
  }
};

// The 99th percentile of the finite values, so that a few wild samples do not flatten the rest.
double UpperValue(std::vector<double> values, double atLeast) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return atLeast;
  const auto k = values.begin() + std::ptrdiff_t(0.99 * double(values.size() - 1));
  std::nth_element(values.begin(), k, values.end());
  return std::max(atLeast, 1.15 * *k);
}

Axes MakeAxes(const std::vector<StatusPoint>& points, const DistrustPlotLimits& limits) {
  Axes axes;
  axes.t0_s = points.front().time_s;
  axes.t1_s = std::max(points.back().time_s, axes.t0_s + 1.0);
  std::vector<double> distrust, error;
  for (const StatusPoint& p : points) {
    distrust.push_back(TipLeads(limits) ? p.tipDistrust_mm : p.distrust);
    error.push_back(p.tipError_mm);
  }
  const double threshold = TipLeads(limits) ? limits.tipThreshold_mm : limits.threshold;
  axes.maxDistrust = UpperValue(distrust, 1.5 * threshold);
  axes.maxError_mm = UpperValue(error, 3.0 * limits.errorLimit_mm);
  axes.maxDelta = TipLeads(limits) && limits.threshold > 0.0
                      ? axes.maxDistrust * limits.threshold / limits.tipThreshold_mm
                      : axes.maxDistrust;
  return axes;
}

void Label(cv::Mat& canvas, const std::string& text, cv::Point at, const cv::Scalar& colour,
           double scale = 0.5) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value < 10 ? "%.1f" : "%.0f", value);
  return text;
}

void DrawDashed(cv::Mat& canvas, cv::Point from, cv::Point to, const cv::Scalar& colour) {
  for (int x = from.x; x < to.x; x += 14) {
    cv::line(canvas, {x, from.y}, {std::min(x + 8, to.x), to.y}, colour, 2, cv::LINE_AA);
  }
}

void DrawFrame(cv::Mat& canvas, const Axes& axes, bool withError, bool tipLeads) {
  const cv::Rect& a = axes.area;
  for (int k = 0; k <= 5; ++k) {
    const int y = a.y + a.height - k * a.height / 5;
    cv::line(canvas, {a.x, y}, {a.x + a.width, y}, kGrid, 1);
    Label(canvas, Number(axes.maxDistrust * k / 5), {a.x - 50, y + 5}, kDistrustColour);
    if (withError)
      Label(canvas, Number(axes.maxError_mm * k / 5), {a.x + a.width + 8, y + 5}, kErrorColour);
  }
  const double span_s = axes.t1_s - axes.t0_s;
  const double step_s = span_s > 600 ? 120 : span_s > 120 ? 30 : span_s > 30 ? 10 : 2;
  for (double t = 0; t <= span_s; t += step_s) {
    const int x = axes.X(axes.t0_s + t);
    cv::line(canvas, {x, a.y}, {x, a.y + a.height}, kGrid, 1);
    Label(canvas, Number(t), {x - 10, a.y + a.height + 56}, kInk);
  }
  cv::rectangle(canvas, a, kInk, 1);
  Label(canvas, "time (s)", {a.x + a.width / 2 - 30, a.y + a.height + 80}, kInk);
  Label(canvas, tipLeads ? "mm" : "distrust", {a.x - 80, a.y - 15}, kDistrustColour);
  if (withError)
    Label(canvas, "true tip error (mm)", {a.x + a.width - 130, a.y - 15}, kErrorColour);
}

// A series as a polyline, broken where the value is unknown or samples are far apart.
template <typename Value>
void DrawSeries(cv::Mat& canvas, const Axes& axes, const std::vector<StatusPoint>& points,
                Value value, double top, const cv::Scalar& colour) {
  std::vector<cv::Point> line;
  double last_s = -1e300;
  const auto flush = [&] {
    if (line.size() > 1) cv::polylines(canvas, line, false, colour, 1, cv::LINE_AA);
    line.clear();
  };
  for (const StatusPoint& p : points) {
    const double v = value(p);
    if (!std::isfinite(v) || p.time_s - last_s > 0.5) flush();
    if (!std::isfinite(v)) continue;
    line.emplace_back(axes.X(p.time_s), axes.Y(v, top));
    last_s = p.time_s;
  }
  flush();
}

void DrawStateStrip(cv::Mat& canvas, const Axes& axes, const std::vector<StatusPoint>& points) {
  const int y = axes.area.y + axes.area.height + 8;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double end_s = i + 1 < points.size() ? points[i + 1].time_s : axes.t1_s;
    const int x0 = axes.X(points[i].time_s);
    const int x1 =
        std::max(x0 + (points[i].state == TrustState::kCorrected ? 2 : 1), axes.X(end_s));
    cv::rectangle(canvas, cv::Rect(x0, y, x1 - x0, 24), StateColour(points[i].state), cv::FILLED);
  }
}

void DrawLegend(cv::Mat& canvas, const Axes& axes, const DistrustPlotLimits& limits,
                bool withError) {
  int x = axes.area.x;
  const int y = 28;
  const auto entry = [&](const cv::Scalar& colour, const std::string& text) {
    cv::line(canvas, {x, y - 5}, {x + 24, y - 5}, colour, 3);
    Label(canvas, text, {x + 30, y}, kInk);
    x += 40 + int(text.size()) * 9;
  };
  if (TipLeads(limits)) {
    // Short entries: the legend shares its row with the right-hand axis's title.
    entry(kDistrustColour, "tip distrust");
    entry(kThresholdColour, "threshold " + Number(limits.tipThreshold_mm) + " mm");
    entry(kSecondColour, "delta, " + Number(limits.threshold) + " on the line");
  } else {
    entry(kDistrustColour, "distrust");
    entry(kThresholdColour, "threshold " + Number(limits.threshold));
  }
  if (withError) {
    entry(kErrorColour, "true tip error");
    entry(kErrorColour, (TipLeads(limits) ? "limit " : "error limit ") +
                            Number(limits.errorLimit_mm) +
                            (TipLeads(limits) ? " mm" : " mm (dashed)"));
  }
  for (const TrustState s :
       {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected, TrustState::kUnknown}) {
    cv::rectangle(canvas, cv::Rect(x, y - 12, 14, 14), StateColour(s), cv::FILLED);
    Label(canvas, ToString(s), {x + 18, y}, kInk);
    x += 30 + int(std::string(ToString(s)).size()) * 10;
  }
}

}  // namespace

void WriteDistrustPlot(const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                       const std::string& path) {
  // Statuses come in the order they were sent; those for silence carry the host's clock, which
  // may run a little ahead of the samples' own time.
  std::vector<StatusPoint> points = evaluation.points;
  std::stable_sort(points.begin(), points.end(),
                   [](const StatusPoint& a, const StatusPoint& b) { return a.time_s < b.time_s; });
  cv::Mat canvas(640, 1600, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!points.empty()) {
    const Axes axes = MakeAxes(points, limits);
    const bool withError = std::any_of(points.begin(), points.end(), [](const StatusPoint& p) {
      return std::isfinite(p.tipError_mm);
    });
    DrawFrame(canvas, axes, withError, TipLeads(limits));
    DrawStateStrip(canvas, axes, points);
    const cv::Rect& a = axes.area;
    if (withError) {
      const int limitY = axes.Y(limits.errorLimit_mm, axes.maxError_mm);
      DrawDashed(canvas, {a.x, limitY}, {a.x + a.width, limitY}, kErrorColour);
      DrawSeries(
          canvas, axes, points, [](const StatusPoint& p) { return p.tipError_mm; },
          axes.maxError_mm, kErrorColour);
    }
    const bool tipLeads = TipLeads(limits);
    DrawSeries(
        canvas, axes, points, [](const StatusPoint& p) { return p.distrust; }, axes.maxDelta,
        tipLeads ? kSecondColour : kDistrustColour);
    if (tipLeads) {
      DrawSeries(
          canvas, axes, points, [](const StatusPoint& p) { return p.tipDistrust_mm; },
          axes.maxDistrust, kDistrustColour);
    }
    const int thresholdY =
        axes.Y(tipLeads ? limits.tipThreshold_mm : limits.threshold, axes.maxDistrust);
    cv::line(canvas, {a.x, thresholdY}, {a.x + a.width, thresholdY}, kThresholdColour, 2,
             cv::LINE_AA);
    DrawLegend(canvas, axes, limits, withError);
  }
  if (!cv::imwrite(path, canvas)) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace emtrust
