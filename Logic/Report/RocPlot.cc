#include "Report/RocPlot.h"

#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace emtrust {
namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
// One colour per criterion, in order (BGR), distinct in print and for colour-blind readers.
const cv::Scalar kCurveColours[] = {{178, 114, 0},   {0, 94, 213},   {115, 158, 0},
                                    {167, 121, 204}, {66, 228, 240}, {233, 180, 86}};

const cv::Rect kArea{90, 80, 620, 620};

cv::Point At(double falsePositiveRate, double truePositiveRate) {
  return {kArea.x + int(std::lround(falsePositiveRate * kArea.width)),
          kArea.y + kArea.height - int(std::lround(truePositiveRate * kArea.height))};
}

void Label(cv::Mat& canvas, const std::string& text, cv::Point at, const cv::Scalar& colour,
           double scale = 0.5) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string Format(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

void DrawAxes(cv::Mat& canvas) {
  for (int k = 0; k <= 10; ++k) {
    const cv::Point x = At(0.1 * k, 0.0), y = At(0.0, 0.1 * k);
    cv::line(canvas, x, At(0.1 * k, 1.0), kGrid, 1);
    cv::line(canvas, y, At(1.0, 0.1 * k), kGrid, 1);
    if (k % 2 == 0) {
      Label(canvas, Format("%.1f", 0.1 * k), {x.x - 12, x.y + 22}, kInk);
      Label(canvas, Format("%.1f", 0.1 * k), {y.x - 40, y.y + 5}, kInk);
    }
  }
  cv::rectangle(canvas, kArea, kInk, 1);
  cv::line(canvas, At(0, 0), At(1, 1), kGrid * 0.8, 1, cv::LINE_AA);  // chance
  Label(canvas, "false positive rate (1 - specificity)",
        {kArea.x + 170, kArea.y + kArea.height + 50}, kInk);
  Label(canvas, "true positive rate (sensitivity)", {10, kArea.y - 14}, kInk);
}

void DrawCurve(cv::Mat& canvas, const RocSummary& roc, const cv::Scalar& colour) {
  std::vector<cv::Point> line;
  for (const RocPoint& p : roc.curve) line.push_back(At(p.falsePositiveRate, p.truePositiveRate));
  cv::polylines(canvas, line, false, colour, 2, cv::LINE_AA);
  const cv::Point best = At(1.0 - roc.specificity, roc.truePositiveRate);
  cv::circle(canvas, best, 6, colour, 2, cv::LINE_AA);
  Label(canvas, Format("J %.2f at %.2f", roc.jMax, roc.threshold), {best.x + 9, best.y + 16},
        colour, 0.45);
}

cv::Mat RocCanvas(const std::vector<RocSummary>& rocs, const std::string& title) {
  cv::Mat canvas(780, 1120, CV_8UC3, cv::Scalar(255, 255, 255));
  DrawAxes(canvas);
  Label(canvas, title, {kArea.x, 32}, kInk, 0.6);
  int legendY = kArea.y + 20;
  for (std::size_t k = 0; k < rocs.size(); ++k) {
    const RocSummary& roc = rocs[k];
    const cv::Scalar& colour = kCurveColours[k % (sizeof kCurveColours / sizeof *kCurveColours)];
    const std::string criterion = Format("error >= %.1f mm", roc.criterion_mm);
    if (roc.curve.empty()) {
      Label(canvas, criterion + ": one class only", {kArea.x + kArea.width + 30, legendY}, kInk);
    } else {
      DrawCurve(canvas, roc, colour);
      cv::line(canvas, {kArea.x + kArea.width + 30, legendY - 5},
               {kArea.x + kArea.width + 54, legendY - 5}, colour, 3);
      Label(canvas, criterion + Format(", AUC %.2f", roc.auc),
            {kArea.x + kArea.width + 60, legendY}, kInk);
    }
    legendY += 28;
  }
  return canvas;
}

void Write(const cv::Mat& canvas, const std::string& path) {
  if (!cv::imwrite(path, canvas)) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace

void WriteRocPlot(const std::vector<RocSummary>& rocs, const std::string& path) {
  Write(RocCanvas(rocs, "ROC of the distrust for tip errors of at least each criterion"), path);
}

void WriteRocPanels(const std::vector<RocPanel>& panels, const std::string& path) {
  std::vector<cv::Mat> canvases;
  for (const RocPanel& panel : panels) canvases.push_back(RocCanvas(panel.rocs, panel.title));
  cv::Mat row;
  cv::hconcat(canvases, row);
  Write(row, path);
}

}  // namespace emtrust
