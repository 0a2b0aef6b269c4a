#include "Vision/CameraCalibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

constexpr const char* kSource = "camera calibration";

Rigid3 PoseOf(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  cv::cv2eigen(rotation, r);
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return pose;
}

double NormalSpread_deg(const std::vector<Rigid3>& boardToCamera) {
  double spread = 0.0;
  for (std::size_t i = 0; i < boardToCamera.size(); ++i) {
    for (std::size_t j = i + 1; j < boardToCamera.size(); ++j) {
      const Eigen::Vector3d a = boardToCamera[i].linear().col(2);
      const Eigen::Vector3d b = boardToCamera[j].linear().col(2);
      spread = std::max(spread, DegFromRad(std::atan2(a.cross(b).norm(), a.dot(b))));
    }
  }
  return spread;
}

}  // namespace

std::vector<cv::Point3f> CalibrationBoard::ObjectPoints() const {
  std::vector<cv::Point3f> points;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      points.emplace_back(float(column * spacing_mm), float(row * spacing_mm), 0.0f);
    }
  }
  return points;
}

std::optional<std::vector<cv::Point2f>> FindBoard(const cv::Mat& grey,
                                                  const CalibrationBoard& board) {
  std::vector<cv::Point2f> points;
  const cv::Size size(board.columns, board.rows);
  if (board.pattern == CalibrationBoard::Pattern::kCircleGrid) {
    if (!cv::findCirclesGrid(grey, size, points, cv::CALIB_CB_SYMMETRIC_GRID)) return std::nullopt;
    return points;
  }
  if (!cv::findChessboardCorners(grey, size, points,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return std::nullopt;
  }
  cv::cornerSubPix(grey, points, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  return points;
}

CameraIntrinsicsResult CalibrateIntrinsics(const std::vector<std::vector<cv::Point2f>>& views,
                                           const CalibrationBoard& board, int width_px,
                                           int height_px, const CameraCalibrationOptions& options) {
  if (int(views.size()) < options.minViews) {
    throw InputError(kSource, "views with the board found",
                     "at least " + std::to_string(options.minViews), std::to_string(views.size()));
  }
  const std::vector<std::vector<cv::Point3f>> objects(views.size(), board.ObjectPoints());
  cv::Mat k, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0.0;
  try {
    rms = cv::calibrateCamera(objects, views, cv::Size(width_px, height_px), k, distortion, rvecs,
                              tvecs, options.fixK3 ? cv::CALIB_FIX_K3 : 0);
  } catch (const cv::Exception& error) {
    throw InputError(kSource, "cv::calibrateCamera", "a solution", error.what());
  }
  std::vector<Rigid3> boardToCamera;
  for (std::size_t i = 0; i < views.size(); ++i)
    boardToCamera.push_back(PoseOf(rvecs[i], tvecs[i]));
  const double spread_deg = NormalSpread_deg(boardToCamera);
  if (spread_deg < options.minNormalSpread_deg) {
    throw InputError(kSource, "board tilts",
                     "views with board normals at least " +
                         std::to_string(options.minNormalSpread_deg) + " deg apart",
                     "all views nearly parallel (" + std::to_string(spread_deg) + " deg)");
  }
  LensDistortion lens;
  lens.k1 = distortion.at<double>(0);
  lens.k2 = distortion.at<double>(1);
  lens.p1 = distortion.at<double>(2);
  lens.p2 = distortion.at<double>(3);
  lens.k3 = distortion.at<double>(4);
  try {
    const CameraModel camera(width_px, height_px, k.at<double>(0, 0), k.at<double>(1, 1),
                             k.at<double>(0, 2), k.at<double>(1, 2), lens);
    return CameraIntrinsicsResult{camera, rms, boardToCamera, spread_deg};
  } catch (const InputError& error) {
    throw InputError(std::string(kSource) + ": the fitted model: " + error.what());
  }
}

CameraToLapBodyResult CalibrateCameraToLapBody(const std::vector<Rigid3>& lapBodyToTracker,
                                               const std::vector<Rigid3>& boardToCamera,
                                               TrackerNoise cameraPoseNoise) {
  if (lapBodyToTracker.size() != boardToCamera.size()) {
    throw InputError(kSource, "poses", "one LapBodyToTracker per view",
                     std::to_string(lapBodyToTracker.size()) + " for " +
                         std::to_string(boardToCamera.size()) + " views");
  }
  std::vector<HandEyeStation> stations;
  for (std::size_t i = 0; i < boardToCamera.size(); ++i) {
    stations.push_back(
        HandEyeStation{lapBodyToTracker[i], Rigid3::Identity(), boardToCamera[i].inverse()});
  }
  HandEyeOptions options;
  options.refinement.noise.shaftBody = kPaperOpticalNoise;
  // The Tracker is its own frame: no noise, but a tiny one keeps the loop covariance regular.
  options.refinement.noise.emBody = TrackerNoise{1e-3, 1e-3};
  options.refinement.noise.shaftSensor = cameraPoseNoise;
  options.transmitter = TransmitterModel::kMoving;
  const HandEyeResult handEye = CalibrateHandEye(stations, options);
  return CameraToLapBodyResult{handEye.shaftToShaftBody, handEye.emTrackerToEmBody,
                               handEye.residualRms_mm, handEye.residualRms_deg};
}

}  // namespace emtrust
