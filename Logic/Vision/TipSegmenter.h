#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"
#include "Vision/TipEdgeSelection.h"

namespace emtrust {

// A parallelogram of the undistorted image laid along the predicted tip, resampled into a
// rectangle: its pixel (s, t), 0 ≤ s < length, 0 ≤ t < width, is the undistorted pixel
// origin + s · step + t · across (two vectors, neither of them necessarily a unit).
struct PixelStrip {
  PixelPoint origin;
  double stepX = 1.0;
  double stepY = 0.0;
  double acrossX = 0.0;
  double acrossY = 1.0;
  int length_px = 0;
  int width_px = 0;

  bool empty() const { return length_px <= 0 || width_px <= 0; }
  double pixelCount() const { return double(length_px) * double(width_px); }
  PixelPoint At(double s_px, double t_px) const {
    return PixelPoint{origin.x_px + s_px * stepX + t_px * acrossX,
                      origin.y_px + s_px * stepY + t_px * acrossY};
  }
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

// Line segments of the undistorted laparoscope image inside a strip along the predicted tip.
// Per frame only the distorted pixels the strip draws from are turned grey (one channel is then
// resampled, not three); a map from each strip pixel to its distorted source pixel (the lens
// model, evaluated exactly) undistorts and straightens the strip in one cv::remap, and Canny
// and HoughLinesP run on it. Only the strip is processed, not the bounding box of a tip lying
// across the image, which is several times larger. The buffers are views into storage that only
// grows, so a stream of frames allocates nothing of ours once the largest strip has been seen
// (OpenCV's remap, Canny and HoughLinesP still allocate inside, ~125 times a frame).
class TipSegmenter {
 public:
  explicit TipSegmenter(const CameraModel& camera);

  const CameraModel& camera() const { return camera_; }

  // Segments of `strip` in undistorted pixels of the whole image. `frame` has the camera's size,
  // bytes red, green, blue. Strip pixels whose source lies outside the frame repeat its border.
  void Segment(const Rgb8View& frame, const PixelStrip& strip, const SegmentationOptions& options,
               std::vector<ImageSegment>* segments);

  // The grey undistorted strip of the last Segment call and its edges (for figures).
  const cv::Mat& lastGrey() const { return grey_; }
  const cv::Mat& lastEdges() const { return edges_; }

 private:
  // Fills map_ with the distorted source pixel of every strip pixel; returns their bounding box
  // clipped to the frame (empty when the strip draws nothing from it).
  cv::Rect MapStrip(const PixelStrip& strip);

  CameraModel camera_;
  std::vector<unsigned char> mapStorage_, sourceStorage_, greyStorage_, edgeStorage_;
  cv::Mat map_;     // CV_32FC2: source pixel in the grey source box, per strip pixel
  cv::Mat source_;  // grey frame pixels inside the box the strip draws from
  cv::Mat grey_;
  cv::Mat edges_;
  std::vector<cv::Vec4i> lines_;
};

}  // namespace emtrust
