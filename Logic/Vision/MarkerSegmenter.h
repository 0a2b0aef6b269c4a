#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"

namespace emtrust {

// The apparent radius, in undistorted pixels, of a sphere of `diameter_mm` centred at
// `centre_mm` (Camera frame): f̂ · tan α, α the half-angle of the cone tangent to the sphere,
// f̂ = (fx + fy) / 2. Zero when the camera centre lies inside the sphere or behind it.
double MarkerRadius_px(const CameraModel& camera, const Eigen::Vector3d& centre_mm,
                       double diameter_mm);

// What a search found.
enum class MarkerStatus {
  kFound,
  kOutOfView,      // the predicted position is not in the frame
  kPartial,        // the bright blob near the prediction is not a whole round marker: cut by
                   // the image border, or partly hidden (its outline is no circle)
  kNonePlausible,  // no bright blob of a marker's area near the prediction
};
// "found", "out of view", "partial or occluded", "none plausible".
const char* MarkerStatusName(MarkerStatus status);

struct MarkerSearchOptions {
  // How far the marker's centre may lie from the prediction (undistorted pixels).
  double searchRadius_px = 30.0;
  // A marker pixel's darkest channel is at least this bright (0–255): retro-reflective spheres
  // under the laparoscope's light are near white, tissue is red or yellow (its blue is low).
  double minimumBrightness = 150.0;
  // A blob's area within this factor of the expected disc's either way (distorted pixels).
  double areaFactor = 2.5;
  // The fitted radius within this factor of the expected one either way.
  double radiusFactor = 1.35;
  // RMS distance of the blob's outline from the fitted circle (undistorted pixels).
  double maximumOutlineResidual_px = 0.6;
};

struct MarkerDetection {
  MarkerStatus status = MarkerStatus::kNonePlausible;
  // When found: the projection of the sphere's centre in undistorted pixels (the space of
  // CameraModel::UndistortedPixel), and its apparent radius (as MarkerRadius_px gives it).
  PixelPoint centre;
  double radius_px = 0.0;
  double outlineResidual_px = 0.0;  // of the chosen blob (also when partial)
  int area_px = 0;                  // of the chosen blob, distorted pixels
  int edgePoints = 0;
};

// Finds a passive marker's centre in a laparoscope frame near a predicted position.
//
// The darkest channel of the frame in a square around the prediction (distorted pixels) is
// thresholded (Otsu's, but no lower than the minimum brightness), and cv::
// connectedComponentsWithStats gives the bright blobs. Of those with a marker's area and not
// reaching the square's border, the nearest to the prediction whose outline is a circle wins.
// Its outline is taken to sub-pixel precision (the threshold crossing between each inside pixel
// and its outside 4-neighbours), undistorted by the CameraModel, and the cone tangent to the
// sphere fitted to those rays (linear least squares: u_i · c / cos α = 1): c is the ray through
// the sphere's centre. The blob's centroid is not: a sphere seen off the axis projects to an
// ellipse whose centre lies outwards of the centre's projection, by f · tan θ · sec² θ · α²
// (6 px for the 11.5 mm sphere 5 cm away, 30° off the axis), and the lens distorts it further.
//
// Buffers have the frame's size and are allocated at construction; a stream of frames allocates
// nothing of ours once the longest outline has been seen (cv::connectedComponentsWithStats
// still allocates inside: 18 times a call with Debian's OpenCV 4.6).
class MarkerSegmenter {
 public:
  explicit MarkerSegmenter(const CameraModel& camera);

  const CameraModel& camera() const { return camera_; }

  // `frame` has the camera's size (else InputError), bytes red, green, blue; `predicted` and
  // `expectedRadius_px` are undistorted pixels (e.g. the optical projection and
  // MarkerRadius_px). The result stays valid until the next call.
  const MarkerDetection& Find(const Rgb8View& frame, const PixelPoint& predicted,
                              double expectedRadius_px, const MarkerSearchOptions& options = {});

 private:
  void DarkestChannel(const Rgb8View& frame, const cv::Rect& box);

  CameraModel camera_;
  double focal_px_;
  cv::Mat grey_;    // CV_8U, frame-sized: the darkest channel, inside the search box
  cv::Mat mask_;    // CV_8U, frame-sized
  cv::Mat labels_;  // CV_32S, frame-sized
  cv::Mat stats_;
  cv::Mat centroids_;
  std::vector<Eigen::Vector3d> rays_;  // the outline's unit rays
  MarkerDetection result_;
};

}  // namespace emtrust
