#pragma once

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "Core/Calibration/HandEyeCalibration.h"
#include "Core/Geometry/RigidTransform.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// A planar calibration target. Chessboard: `columns` × `rows` inner corners, `spacing_mm` the
// square's side. Circle grid (symmetric): `columns` × `rows` circle centres `spacing_mm` apart.
// Board coordinates: x along a row, y down the columns, z = 0 on the board, millimetres.
struct CalibrationBoard {
  enum class Pattern { kChessboard, kCircleGrid };
  Pattern pattern = Pattern::kChessboard;
  int columns = 9;
  int rows = 6;
  double spacing_mm = 10.0;

  std::vector<cv::Point3f> ObjectPoints() const;
};

// The board's features in one grey image (cv::findChessboardCorners refined by
// cv::cornerSubPix, or cv::findCirclesGrid); nullopt when the whole board is not found.
std::optional<std::vector<cv::Point2f>> FindBoard(const cv::Mat& grey,
                                                  const CalibrationBoard& board);

struct CameraCalibrationOptions {
  int minViews = 5;
  // Zhang's method needs the board seen at different tilts: with all its planes parallel the
  // focal length is not determined. The largest angle between two views' board normals must
  // reach this.
  double minNormalSpread_deg = 10.0;
  bool fixK3 = true;  // a laparoscope's barrel distortion is described by k1, k2 (and p1, p2)
};

struct CameraIntrinsicsResult {
  CameraModel camera;
  double reprojectionRms_px = 0.0;
  std::vector<Rigid3> boardToCamera;  // per view, in the order given
  double normalSpread_deg = 0.0;
};

// Intrinsics and distortion by cv::calibrateCamera from the board's features in each view
// (all views the image size `width` × `height`). Throws InputError saying why when fewer than
// `minViews` are given, when the board's normals spread too little, or when OpenCV fails.
CameraIntrinsicsResult CalibrateIntrinsics(const std::vector<std::vector<cv::Point2f>>& views,
                                           const CalibrationBoard& board, int width_px,
                                           int height_px,
                                           const CameraCalibrationOptions& options = {});

struct CameraToLapBodyResult {
  Rigid3 cameraToLapBody = Rigid3::Identity();
  Rigid3 boardToTracker = Rigid3::Identity();
  double residualRms_mm = 0.0;
  double residualRms_deg = 0.0;
};

// CameraToLapBody by the project's hand-eye solver (CalibrateHandEye: Daniilidis' closed form,
// then Levenberg–Marquardt): with the board still in the Tracker frame,
//   LapBodyToTracker_i · CameraToLapBody == BoardToTracker · CameraToBoard_i,
// which is the hand-eye loop with ShaftBody = LapBody, Shaft = Camera, EmTracker = Board and
// EmBody = Tracker (the identity). `cameraPoseNoise` is the board pose's noise from the images.
// Throws InputError when the views' rotation axes are nearly parallel (as CalibrateHandEye).
CameraToLapBodyResult CalibrateCameraToLapBody(const std::vector<Rigid3>& lapBodyToTracker,
                                               const std::vector<Rigid3>& boardToCamera,
                                               TrackerNoise cameraPoseNoise = {0.2, 0.1});

}  // namespace emtrust
