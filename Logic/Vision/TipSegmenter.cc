#include "Vision/TipSegmenter.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "Core/Geometry/InputError.h"
#include "Vision/ImageBufferMat.h"

namespace emtrust {

namespace {

cv::Matx33d CameraMatrix(const CameraModel& camera) {
  return cv::Matx33d(camera.fx_px(), 0.0, camera.cx_px(), 0.0, camera.fy_px(), camera.cy_px(), 0.0,
                     0.0, 1.0);
}

}  // namespace

TipSegmenter::TipSegmenter(const CameraModel& camera) : camera_(camera) {
  const LensDistortion& d = camera.distortion();
  const cv::Matx<double, 1, 5> coefficients(d.k1, d.k2, d.p1, d.p2, d.k3);
  const cv::Matx33d k = CameraMatrix(camera);
  cv::initUndistortRectifyMap(k, coefficients, cv::noArray(), k,
                              cv::Size(camera.width_px(), camera.height_px()), CV_16SC2, mapFixed_,
                              mapFraction_);
}

void TipSegmenter::Segment(const Rgb8Image& frame, const PixelRect& roi,
                           const SegmentationOptions& options,
                           std::vector<ImageSegment>* segments) {
  segments->clear();
  if (frame.width != camera_.width_px() || frame.height != camera_.height_px()) {
    throw InputError("tip segmentation", "frame size",
                     std::to_string(camera_.width_px()) + " x " +
                         std::to_string(camera_.height_px()) + " (the calibrated camera's)",
                     std::to_string(frame.width) + " x " + std::to_string(frame.height));
  }
  const cv::Rect rect = cv::Rect(roi.x, roi.y, roi.width, roi.height) &
                        cv::Rect(0, 0, camera_.width_px(), camera_.height_px());
  if (rect.empty()) return;
  // Replicated borders: where the undistorted region reaches beyond the lens's picture, a black
  // fill would add a strong curved edge of its own.
  cv::remap(AsMat(frame), undistorted_, mapFixed_(rect), mapFraction_(rect), cv::INTER_LINEAR,
            cv::BORDER_REPLICATE);
  cv::cvtColor(undistorted_, grey_, cv::COLOR_RGB2GRAY);
  cv::Canny(grey_, edges_, options.cannyLow, options.cannyHigh, options.cannyAperture, true);
  cv::HoughLinesP(edges_, lines_, options.houghRho_px, options.houghTheta_deg * CV_PI / 180.0,
                  options.houghVotes, options.minSegmentLength_px, options.maxSegmentGap_px);
  for (const cv::Vec4i& line : lines_) {
    segments->push_back(
        ImageSegment{PixelPoint{double(line[0] + rect.x), double(line[1] + rect.y)},
                     PixelPoint{double(line[2] + rect.x), double(line[3] + rect.y)}});
  }
}

}  // namespace emtrust
