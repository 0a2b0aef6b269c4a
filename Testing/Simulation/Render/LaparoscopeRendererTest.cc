#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "SampleScenes.h"
#include "Simulation/Render/CylinderOutline.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "Support/AllocationCounter.h"
#include "Vision/ImageBufferMat.h"

namespace emtrust {
namespace {

// How much a tool changes each pixel: the sum over the channels of |frame − tissue|, zero
// wherever the tool covers nothing.
cv::Mat ToolContrast(const Rgb8Image& frame, const Rgb8Image& background) {
  cv::Mat difference;
  cv::absdiff(AsMat(frame), AsMat(background), difference);
  cv::Mat contrast;
  cv::transform(difference, contrast, cv::Matx13f(1, 1, 1));
  cv::Mat contrastDouble;
  contrast.convertTo(contrastDouble, CV_64F);
  return contrastDouble;
}

double Bilinear(const cv::Mat& image, const PixelPoint& p) {
  const int u = static_cast<int>(std::floor(p.x_px));
  const int v = static_cast<int>(std::floor(p.y_px));
  const double fu = p.x_px - u;
  const double fv = p.y_px - v;
  auto at = [&](int du, int dv) { return image.at<double>(v + dv, u + du); };
  return (1 - fv) * ((1 - fu) * at(0, 0) + fu * at(1, 0)) +
         fv * ((1 - fu) * at(0, 1) + fu * at(1, 1));
}

// Where the rendered edge crosses the analytic outline's outward normal at undistorted pixel
// q: the offset (px) at which the tool's contrast, sampled in the distorted frame from outside
// inwards, first reaches half its value one pixel inside. Coverage ramps linearly across the
// edge pixel, so that is the silhouette, up to the shading's change over a pixel.
double EdgeOffset_px(const cv::Mat& contrast, const CameraModel& camera, const PixelLine& outward,
                     double qu, double qv) {
  auto sample = [&](double t) {
    const NormalisedPoint ray{(qu + t * outward.a - camera.cx_px()) / camera.fx_px(),
                              (qv + t * outward.b - camera.cy_px()) / camera.fy_px()};
    return Bilinear(contrast, camera.Distort(ray));
  };
  const double half = 0.5 * sample(-1.0);
  constexpr double kStep = 0.01;
  for (double t = 2.0; t > -1.0; t -= kStep) {
    const double a = sample(t) - half;
    const double b = sample(t - kStep) - half;
    if (b >= 0.0) return t - kStep * a / (a - b);
  }
  return 1e9;  // no crossing: no edge here
}

struct EdgeCheck {
  int points = 0;
  double worst_px = 0.0;
  double sum_px = 0.0;  // signed, outwards positive
};

// Samples both outline lines next to the tool's axis, away from its ends and the image border,
// and measures the rendered edge's offset from the line at each.
EdgeCheck CheckOutline(const Rgb8Image& frame, const Rgb8Image& background,
                       const CameraModel& camera, const ToolCylinder& tool) {
  const cv::Mat contrast = ToolContrast(frame, background);
  const std::optional<CylinderOutline> outline = OutlineOf(tool, camera);
  EXPECT_TRUE(outline);
  EdgeCheck check;
  const double radius_mm = 0.5 * tool.diameter_mm;
  for (double s = 2 * radius_mm; s <= tool.length_mm - 2 * radius_mm; s += 2.0) {
    const Eigen::Vector3d p = tool.base_mm + s * tool.direction.normalized();
    const PixelPoint axis = camera.UndistortedPixel({p.x() / p.z(), p.y() / p.z()});
    for (const PixelLine& line : outline->lines) {
      const double d = line.SignedDistance_px(axis.x_px, axis.y_px);
      // Orient the line's normal outwards, away from the axis.
      const PixelLine outward = d < 0 ? line : PixelLine{-line.a, -line.b, -line.c};
      const double qu = axis.x_px - outward.SignedDistance_px(axis.x_px, axis.y_px) * outward.a;
      const double qv = axis.y_px - outward.SignedDistance_px(axis.x_px, axis.y_px) * outward.b;
      const PixelPoint q = camera.Distort(
          {(qu - camera.cx_px()) / camera.fx_px(), (qv - camera.cy_px()) / camera.fy_px()});
      if (q.x_px < 4 || q.y_px < 4 || q.x_px > camera.width_px() - 5 ||
          q.y_px > camera.height_px() - 5) {
        continue;
      }
      const double offset = EdgeOffset_px(contrast, camera, outward, qu, qv);
      ++check.points;
      check.sum_px += offset;
      check.worst_px = std::max(check.worst_px, std::abs(offset));
    }
  }
  return check;
}

LaparoscopeScene TipOnly() {
  LaparoscopeScene scene;
  scene.tip = testing::SampleTip();
  return scene;
}

TEST(LaparoscopeRenderer, TipSilhouetteLiesOnTheAnalyticOutline) {
  for (const CameraModel& camera :
       {CameraModel::DefaultLaparoscope(), CameraModel::DefaultLaparoscope().Scaled(1920, 1080)}) {
    const LaparoscopeRenderer renderer(camera, 3);
    Rgb8Image frame;
    const LaparoscopeFrameInfo info = renderer.Render(TipOnly(), frame);
    EXPECT_GT(info.tipPixels, 1000);
    EXPECT_EQ(info.distractorPixels, 0);
    const EdgeCheck check = CheckOutline(frame, renderer.background(), camera, *TipOnly().tip);
    EXPECT_GT(check.points, 40) << camera.width_px();
    EXPECT_LT(check.worst_px, 0.5) << camera.width_px() << " mean " << check.sum_px / check.points;
  }
}

// The lines the vision-based correction will find: Canny and a probabilistic Hough transform
// on the undistorted frame give segments on both analytic edges.
TEST(LaparoscopeRenderer, CannyAndHoughFindTheTipEdgesOnTheOutline) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const LaparoscopeRenderer renderer(camera, 3);
  Rgb8Image frame;
  renderer.Render(testing::SampleLaparoscopeScene(), frame);
  const cv::Matx33d k(camera.fx_px(), 0, camera.cx_px(), 0, camera.fy_px(), camera.cy_px(), 0, 0,
                      1);
  const LensDistortion& d = camera.distortion();
  cv::Mat undistorted, gray, edges;
  cv::undistort(AsMat(frame), undistorted, k, std::vector<double>{d.k1, d.k2, d.p1, d.p2, d.k3});
  cv::cvtColor(undistorted, gray, cv::COLOR_RGB2GRAY);
  cv::Canny(gray, edges, 40, 120);
  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(edges, segments, 1, CV_PI / 720, 60, 80, 4);
  const std::optional<CylinderOutline> outline = OutlineOf(testing::SampleTip(), camera);
  ASSERT_TRUE(outline);
  for (const PixelLine& line : outline->lines) {
    double bestLength_px = 0.0;
    for (const cv::Vec4i& s : segments) {
      if (std::abs(line.SignedDistance_px(s[0], s[1])) < 1.5 &&
          std::abs(line.SignedDistance_px(s[2], s[3])) < 1.5) {
        bestLength_px = std::max(bestLength_px, std::hypot(s[2] - s[0], s[3] - s[1]));
      }
    }
    EXPECT_GT(bestLength_px, 100.0);
  }
}

TEST(LaparoscopeRenderer, DistractorIsDrawnWithStraightEdges) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const LaparoscopeRenderer renderer(camera, 3);
  LaparoscopeScene scene;
  scene.distractor = testing::SamplePencil();
  Rgb8Image frame;
  const LaparoscopeFrameInfo info = renderer.Render(scene, frame);
  EXPECT_EQ(info.tipPixels, 0);
  EXPECT_GT(info.distractorPixels, 1000);
  // Straight in the undistorted image: its edges lie on the analytic lines.
  const EdgeCheck check = CheckOutline(frame, renderer.background(), camera, *scene.distractor);
  EXPECT_GT(check.points, 40);
  EXPECT_LT(check.worst_px, 0.5) << "mean " << check.sum_px / check.points;
}

TEST(LaparoscopeRenderer, NearerToolOccludesTheOther) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const LaparoscopeRenderer renderer(camera, 3);
  Rgb8Image frame;
  const LaparoscopeFrameInfo alone = renderer.Render(TipOnly(), frame);
  LaparoscopeScene scene = testing::SampleLaparoscopeScene();
  const LaparoscopeFrameInfo behind = renderer.Render(scene, frame);
  EXPECT_EQ(behind.tipPixels, alone.tipPixels);  // the pencil passes behind the tip
  scene.distractor->base_mm.z() -= 40.0;         // now in front of it
  const LaparoscopeFrameInfo inFront = renderer.Render(scene, frame);
  EXPECT_LT(inFront.tipPixels, alone.tipPixels - 200);
}

TEST(LaparoscopeRenderer, TipOutOfViewLeavesTheTissueAlone) {
  const LaparoscopeRenderer renderer(CameraModel::DefaultLaparoscope(), 3);
  ToolCylinder behind = testing::SampleTip();
  behind.base_mm.z() = -150.0;
  ToolCylinder aside = testing::SampleTip();
  aside.base_mm.x() += 400.0;
  aside.direction = Eigen::Vector3d::UnitX();
  ToolCylinder away = testing::SampleTip();  // crosses the lens plane, pointing backwards
  away.base_mm = Eigen::Vector3d(30.0, 0.0, 5.0);
  away.direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  for (const ToolCylinder& tip : {behind, aside, away}) {
    LaparoscopeScene scene;
    scene.tip = tip;
    Rgb8Image frame;
    EXPECT_EQ(renderer.Render(scene, frame).tipPixels, 0);
    EXPECT_EQ(frame.pixels, renderer.background().pixels);
  }
}

TEST(LaparoscopeRenderer, SameSeedSameFrames) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  Rgb8Image a, b, c;
  LaparoscopeRenderer(camera, 11).Render(testing::SampleLaparoscopeScene(), a);
  LaparoscopeRenderer(camera, 11).Render(testing::SampleLaparoscopeScene(), b);
  LaparoscopeRenderer(camera, 12).Render(testing::SampleLaparoscopeScene(), c);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
}

TEST(LaparoscopeRenderer, ReusedFrameAllocatesNothing) {
  const LaparoscopeRenderer renderer(CameraModel::DefaultLaparoscope(), 3);
  const LaparoscopeScene scene = testing::SampleLaparoscopeScene();
  Rgb8Image frame;
  renderer.Render(scene, frame);
  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 3; ++i) renderer.Render(scene, frame);
  EXPECT_EQ(testing::AllocationCount(), before);
}

}  // namespace
}  // namespace emtrust
