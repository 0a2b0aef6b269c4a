#include "BoardRenderer.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace emtrust::testing {
namespace {

constexpr double kBlack = 25.0;
constexpr double kWhite = 225.0;
constexpr double kBackground = 70.0;

double BoardColour(const CalibrationBoard& board, double x_mm, double y_mm) {
  const double s = board.spacing_mm;
  const double inX = x_mm / s + 1.0;  // squares from −s to columns · s
  const double inY = y_mm / s + 1.0;
  const bool onSquares =
      inX >= 0.0 && inX < board.columns + 1 && inY >= 0.0 && inY < board.rows + 1;
  if (onSquares) {
    return (int(std::floor(inX)) + int(std::floor(inY))) % 2 == 0 ? kBlack : kWhite;
  }
  const bool onMargin =
      inX >= -1.0 && inX < board.columns + 2 && inY >= -1.0 && inY < board.rows + 2;
  return onMargin ? kWhite : kBackground;
}

}  // namespace

BoardRenderer::BoardRenderer(const CameraModel& camera, int samples)
    : camera_(camera), samples_(samples) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  rays_.reserve(std::size_t(camera.width_px()) * std::size_t(camera.height_px()) *
                std::size_t(samples * samples));
  for (int v = 0; v < camera.height_px(); ++v) {
    for (int u = 0; u < camera.width_px(); ++u) {
      for (int j = 0; j < samples; ++j) {
        for (int i = 0; i < samples; ++i) {
          const PixelPoint p{u - 0.5 + (i + 0.5) / samples, v - 0.5 + (j + 0.5) / samples};
          const std::optional<NormalisedPoint> ray = camera.Undistort(p);
          rays_.push_back(ray ? Eigen::Vector3f(float(ray->x), float(ray->y), 1.0f)
                              : Eigen::Vector3f(nan, nan, nan));
        }
      }
    }
  }
}

cv::Mat BoardRenderer::Render(const CalibrationBoard& board, const Rigid3& boardToCamera) const {
  cv::Mat image(camera_.height_px(), camera_.width_px(), CV_8UC1);
  const Eigen::Vector3d normal = boardToCamera.linear().col(2);
  const Eigen::Vector3d origin = boardToCamera.translation();
  const Eigen::Matrix3d cameraToBoard = boardToCamera.linear().transpose();
  const double reach = normal.dot(origin);
  std::size_t k = 0;
  for (int v = 0; v < camera_.height_px(); ++v) {
    for (int u = 0; u < camera_.width_px(); ++u) {
      double sum = 0.0;
      for (int s = 0; s < samples_ * samples_; ++s, ++k) {
        const Eigen::Vector3d ray = rays_[k].cast<double>();
        const double facing = normal.dot(ray);
        double colour = kBackground;
        if (std::isfinite(facing) && std::abs(facing) > 1e-9 && reach / facing > 0.0) {
          const Eigen::Vector3d onBoard = cameraToBoard * ((reach / facing) * ray - origin);
          colour = BoardColour(board, onBoard.x(), onBoard.y());
        }
        sum += colour;
      }
      image.at<std::uint8_t>(v, u) = std::uint8_t(std::lround(sum / (samples_ * samples_)));
    }
  }
  return image;
}

Rigid3 BoardView(int k) {
  const Eigen::Vector3d axes[] = {{1, 0, 0},        {0, 1, 0},      {1, 1, 0},     {1, -1, 0.3},
                                  {-1, 0.4, 0},     {0.2, -1, 0.1}, {1, 0.5, 0.5}, {-0.6, -1, 0},
                                  {0.7, 0.2, -0.4}, {0, 1, 1}};
  const double angles_deg[] = {30, -32, 25, 35, -28, 30, 20, 33, -25, 22};
  Rigid3 pose = Rigid3::Identity();
  pose.linear() =
      Eigen::AngleAxisd(RadFromDeg(angles_deg[k]), axes[k].normalized()).toRotationMatrix();
  const Eigen::Vector3d centre(40.0, 25.0, 0.0);  // of the corners, board coordinates
  pose.translation() = Eigen::Vector3d(22.0 * (k % 3 - 1), 18.0 * (k % 2) - 9.0, 125.0 + 3.0 * k) -
                       pose.linear() * centre;
  return pose;
}

}  // namespace emtrust::testing
