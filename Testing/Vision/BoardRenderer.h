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

}  // namespace emtrust::testing
