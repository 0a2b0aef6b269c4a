#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Vision/CameraCalibration.h"
#include "Vision/CameraModel.h"

namespace emtrust::testing {

// Renders a chessboard seen through a CameraModel, lens distortion included, for calibration
// tests with known intrinsics: each pixel is split into `samples` × `samples` sub-pixels whose
// undistorted rays (CameraModel::Undistort, computed once) meet the board's plane; the pixel is
// the mean of their colours, so corners come out antialiased. The squares are framed by a white
// margin one square wide, on a dark background.
class BoardRenderer {
 public:
  BoardRenderer(const CameraModel& camera, int samples = 3);

  // Grey 8-bit image of `board` at `boardToCamera`.
  cv::Mat Render(const CalibrationBoard& board, const Rigid3& boardToCamera) const;

 private:
  CameraModel camera_;
  int samples_;
  std::vector<Eigen::Vector3f> rays_;  // per pixel, per sub-pixel; NaN where none exists
};

// The k-th of ten views (k = 0 … 9) of the default board (9 × 6 inner corners, 10 mm)
// 125–152 mm in front of the camera, spread over the default laparoscope's image (k2 needs the
// corners) and tilted up to ~35° about varied axes: BoardToCamera.
Rigid3 BoardView(int k);

}  // namespace emtrust::testing
