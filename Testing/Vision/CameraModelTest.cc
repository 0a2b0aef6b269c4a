#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <random>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Vision/CameraModel.h"

namespace emtrust {
namespace {

cv::Matx33d CameraMatrix(const CameraModel& camera) {
  return cv::Matx33d(camera.fx_px(), 0, camera.cx_px(), 0, camera.fy_px(), camera.cy_px(), 0, 0, 1);
}

std::vector<double> Coefficients(const CameraModel& camera) {
  const LensDistortion& d = camera.distortion();
  return {d.k1, d.k2, d.p1, d.p2, d.k3};
}

CameraModel StrongLens() {
  return CameraModel(1920, 1080, 1250.0, 1240.0, 975.3, 531.8,
                     LensDistortion{-0.35, 0.14, 1e-3, -8e-4, -0.02});
}

// Points in front of the camera spread over (and a little beyond) the field of view.
std::vector<cv::Point3d> PointsInView(const CameraModel& camera, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x(-0.5 * camera.width_px() / camera.fx_px(),
                                           0.5 * camera.width_px() / camera.fx_px());
  std::uniform_real_distribution<double> y(-0.5 * camera.height_px() / camera.fy_px(),
                                           0.5 * camera.height_px() / camera.fy_px());
  std::uniform_real_distribution<double> z(20.0, 300.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 500; ++i) {
    const double depth = z(random);
    points.emplace_back(x(random) * depth, y(random) * depth, depth);
  }
  return points;
}

TEST(CameraModel, ProjectsAsOpenCvDoes) {
  for (const CameraModel& camera : {CameraModel::DefaultLaparoscope(), StrongLens()}) {
    const std::vector<cv::Point3d> points = PointsInView(camera, 3);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(camera),
                      Coefficients(camera), expected);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::optional<PixelPoint> pixel = camera.Project(points[i].x, points[i].y, points[i].z);
      ASSERT_TRUE(pixel);
      EXPECT_NEAR(pixel->x_px, expected[i].x, 1e-9);
      EXPECT_NEAR(pixel->y_px, expected[i].y, 1e-9);
    }
  }
}

// OpenCV's fixed-point iteration run to convergence (its default stops after 5 steps, ~1e-3 px
// short at the corners of a strong lens).
TEST(CameraModel, UndistortsAsOpenCvDoes) {
  for (const CameraModel& camera : {CameraModel::DefaultLaparoscope(), StrongLens()}) {
    std::vector<cv::Point2d> pixels;
    for (int v = 0; v <= camera.height_px(); v += camera.height_px() / 12) {
      for (int u = 0; u <= camera.width_px(); u += camera.width_px() / 16) {
        pixels.emplace_back(u, v);
      }
    }
    std::vector<cv::Point2d> expected;
    cv::undistortPoints(pixels, expected, CameraMatrix(camera), Coefficients(camera), cv::noArray(),
                        cv::noArray(), cv::TermCriteria(cv::TermCriteria::COUNT, 500, 0.0));
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const std::optional<NormalisedPoint> ray = camera.Undistort({pixels[i].x, pixels[i].y});
      ASSERT_TRUE(ray) << pixels[i];
      EXPECT_NEAR(ray->x, expected[i].x, 1e-9) << pixels[i];
      EXPECT_NEAR(ray->y, expected[i].y, 1e-9) << pixels[i];
      const PixelPoint back = camera.Distort(*ray);
      EXPECT_NEAR(back.x_px, pixels[i].x, 1e-9);
      EXPECT_NEAR(back.y_px, pixels[i].y, 1e-9);
    }
  }
}

TEST(CameraModel, PointsBehindTheCameraHaveNoImage) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  EXPECT_FALSE(camera.Project(1.0, 2.0, 0.0));
  EXPECT_FALSE(camera.Project(1.0, 2.0, -50.0));
  EXPECT_FALSE(camera.Project(1.0, 2.0, std::numeric_limits<double>::quiet_NaN()));
}

// A resized image shows the same rays at the same places relative to the pixel areas.
TEST(CameraModel, ScaledSeesTheSameRays) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const CameraModel large = camera.Scaled(1920, 1080);
  const double sx = 1920.0 / 720.0;
  const double sy = 1080.0 / 576.0;
  for (const cv::Point3d& p : PointsInView(camera, 5)) {
    const PixelPoint small = *camera.Project(p.x, p.y, p.z);
    const PixelPoint big = *large.Project(p.x, p.y, p.z);
    EXPECT_NEAR(big.x_px, (small.x_px + 0.5) * sx - 0.5, 1e-9);
    EXPECT_NEAR(big.y_px, (small.y_px + 0.5) * sy - 0.5, 1e-9);
  }
  EXPECT_EQ(large.width_px(), 1920);
  EXPECT_EQ(large.height_px(), 1080);
}

std::string ErrorOf(int width, int height, double fx, double fy, double cx, double cy,
                    LensDistortion distortion = {}) {
  try {
    CameraModel(width, height, fx, fy, cx, cy, distortion);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(CameraModel, RejectsInvalidParametersNamingThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(0, 576, 500, 500, 360, 288).find("image size"), std::string::npos);
  EXPECT_NE(ErrorOf(720, 576, -500, 500, 360, 288).find("fx"), std::string::npos);
  EXPECT_NE(ErrorOf(720, 576, 500, 0, 360, 288).find("fy"), std::string::npos);
  EXPECT_NE(ErrorOf(720, 576, 500, 500, nan, 288).find("cx"), std::string::npos);
  EXPECT_NE(ErrorOf(720, 576, 500, 500, 360, 288, {0, nan, 0, 0, 0}).find("k2"), std::string::npos);
  // k1 = −1 folds over at normalised radius 0.58, inside the image's corners (0.92).
  EXPECT_NE(ErrorOf(720, 576, 500, 500, 360, 288, {-1.0, 0, 0, 0, 0}).find("fold"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(720, 576, 500, 500, 360, 288, {-0.3, 0.1, 0, 0, 0}), "");
}

// Beyond the radius where the distorted radius stops growing, the polynomial folds back and
// would put a point far to the side of the camera into the image (or millions of pixels away):
// such points have no image.
TEST(CameraModel, PointsBeyondTheFoldOfTheLensModelHaveNoImage) {
  // r (1 − 0.1 r²) grows until r = 1/√0.3 = 1.83, to 1.22, beyond the corners (0.92).
  const CameraModel camera(720, 576, 500, 500, 360, 288, LensDistortion{-0.1, 0, 0, 0, 0});
  EXPECT_TRUE(camera.Project(1.8, 0.0, 1.0).has_value());
  EXPECT_FALSE(camera.Project(1.86, 0.0, 1.0).has_value());
  EXPECT_FALSE(camera.Project(0.0, -1e6, 1e-3).has_value());
  // Without distortion the model holds out to its 168° limit (normalised radius 10).
  const CameraModel pinhole(720, 576, 500, 500, 360, 288);
  EXPECT_TRUE(pinhole.Project(9.9, 0.0, 1.0).has_value());
  EXPECT_FALSE(pinhole.Project(10.1, 0.0, 1.0).has_value());
}

}  // namespace
}  // namespace emtrust
