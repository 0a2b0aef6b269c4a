#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"
#include "Vision/TipEdgeSelection.h"

namespace emtrust {

// A rectangle of pixels, [x, x + width) × [y, y + height).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

// Edge and line detection parameters ("Line Detection": Canny, then the probabilistic Hough
// transform). The defaults suit the 10 mm tip seen from 5–15 cm in PAL or HD frames.
struct SegmentationOptions {
  double cannyLow = 40.0;
  double cannyHigh = 120.0;
  int cannyAperture = 3;
  double houghRho_px = 1.0;
  double houghTheta_deg = 0.5;
  int houghVotes = 40;
  double minSegmentLength_px = 40.0;
  double maxSegmentGap_px = 6.0;
};

// Line segments of the undistorted laparoscope image inside a region of interest. The
// undistortion maps of the whole frame are built once; per frame only the region is resampled
// (cv::remap through the maps' sub-rectangle, which are absolute source coordinates), turned to
// grey, and fed to Canny and HoughLinesP. Every buffer lives here and is reused, so a stream of
// frames allocates nothing once the largest region has been seen.
class TipSegmenter {
 public:
  explicit TipSegmenter(const CameraModel& camera);

  const CameraModel& camera() const { return camera_; }

  // Segments of `roi` (undistorted pixels, clipped to the image) in undistorted pixels of the
  // whole image. `frame` has the camera's size, bytes red, green, blue.
  void Segment(const Rgb8Image& frame, const PixelRect& roi, const SegmentationOptions& options,
               std::vector<ImageSegment>* segments);

  // The grey undistorted region of the last Segment call and its edges (for figures).
  const cv::Mat& lastGrey() const { return grey_; }
  const cv::Mat& lastEdges() const { return edges_; }

 private:
  CameraModel camera_;
  cv::Mat mapFixed_;     // CV_16SC2: integer source pixel, per undistorted pixel
  cv::Mat mapFraction_;  // CV_16UC1: its interpolation table index
  cv::Mat undistorted_;
  cv::Mat grey_;
  cv::Mat edges_;
  std::vector<cv::Vec4i> lines_;
};

}  // namespace emtrust
