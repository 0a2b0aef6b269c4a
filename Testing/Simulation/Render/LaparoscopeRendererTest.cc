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

// The marker's pixels against the analytic cone tangent to the sphere: those whose ray makes an
// angle under the sphere's angular radius with the ray to its centre.
struct MarkerDisc {
  int inside = 0;          // pixels whose centre ray lies inside the cone
  int minimumInner = 255;  // darkest channel over the inner 80 % of the disc (by angle)
  int maximumInner = 0;
};

MarkerDisc AnalyticDisc(const Rgb8Image& frame, const CameraModel& camera,
                        const MarkerSphere& marker) {
  const Eigen::Vector3d centre = marker.centre_mm.normalized();
  const double angularRadius_rad = std::asin(0.5 * marker.diameter_mm / marker.centre_mm.norm());
  MarkerDisc disc;
  for (int v = 0; v < camera.height_px(); ++v) {
    for (int u = 0; u < camera.width_px(); ++u) {
      const std::optional<NormalisedPoint> ray = camera.Undistort({double(u), double(v)});
      if (!ray) continue;
      const double angle_rad =
          std::acos(std::min(1.0, Eigen::Vector3d(ray->x, ray->y, 1.0).normalized().dot(centre)));
      if (angle_rad < angularRadius_rad) ++disc.inside;
      if (angle_rad < 0.8 * angularRadius_rad) {
        const std::uint8_t* p = frame.Row(v) + 3 * u;
        const int darkest = std::min({p[0], p[1], p[2]});
        disc.minimumInner = std::min(disc.minimumInner, darkest);
        disc.maximumInner = std::max(disc.maximumInner, int(std::max({p[0], p[1], p[2]})));
      }
    }
  }
  return disc;
}

// On the axis, near a corner (strong distortion), close and far, in PAL and HD: the marker
// covers the pixels inside its tangent cone, up to its antialiased rim, and glows bright and
// nearly uniform.
TEST(LaparoscopeRenderer, MarkerAppearsWhereItProjects) {
  const std::vector<Eigen::Vector3d> centres = {
      {0.0, 0.0, 60.0}, {-45.0, 32.0, 80.0}, {50.0, -30.0, 150.0}, {12.0, 8.0, 200.0}};
  for (const CameraModel& camera :
       {CameraModel::DefaultLaparoscope(), CameraModel::DefaultLaparoscope().Scaled(1920, 1080)}) {
    const LaparoscopeRenderer renderer(camera, 3);
    for (const Eigen::Vector3d& centre : centres) {
      LaparoscopeScene scene;
      scene.marker = MarkerSphere{centre};
      Rgb8Image frame;
      const LaparoscopeFrameInfo info = renderer.Render(scene, frame);
      const MarkerDisc disc = AnalyticDisc(frame, camera, *scene.marker);
      ASSERT_GT(disc.inside, 100) << centre.transpose();
      // Counting pixels at ≥ 50 % coverage against centres inside the outline differs only
      // along the rim, by well under its length in pixels.
      const double rim_px = 2.0 * std::sqrt(M_PI * disc.inside);
      EXPECT_LT(std::abs(info.markerPixels - disc.inside), 0.25 * rim_px)
          << camera.width_px() << " " << centre.transpose() << ": " << info.markerPixels << " vs "
          << disc.inside;
      EXPECT_EQ(info.tipPixels + info.distractorPixels, 0);
      EXPECT_GE(disc.minimumInner, 200) << centre.transpose();
      EXPECT_LT(disc.maximumInner - disc.minimumInner, 40) << centre.transpose();
    }
  }
}

// The tip passing in front of the marker hides part of it and keeps all of its own pixels; the
// marker in front of the tip hides part of the tip.
TEST(LaparoscopeRenderer, MarkerAndTipOccludeEachOther) {
  const LaparoscopeRenderer renderer(CameraModel::DefaultLaparoscope(), 3);
  Rgb8Image frame;
  const LaparoscopeFrameInfo tipAlone = renderer.Render(TipOnly(), frame);
  const Eigen::Vector3d onAxis =
      testing::SampleTip().base_mm + 85.0 * testing::SampleTip().direction;
  const Eigen::Vector3d aside = onAxis + Eigen::Vector3d(0.0, -7.0, 0.0);
  LaparoscopeScene markerOnly;
  markerOnly.marker = MarkerSphere{aside + Eigen::Vector3d(0.0, 0.0, 15.0)};
  const LaparoscopeFrameInfo markerAlone = renderer.Render(markerOnly, frame);
  LaparoscopeScene behind = TipOnly();
  behind.marker = markerOnly.marker;
  const LaparoscopeFrameInfo hidden = renderer.Render(behind, frame);
  EXPECT_EQ(hidden.tipPixels, tipAlone.tipPixels);
  EXPECT_LT(hidden.markerPixels, markerAlone.markerPixels - 100);
  EXPECT_GT(hidden.markerPixels, 100);
  LaparoscopeScene inFront = TipOnly();
  inFront.marker = MarkerSphere{aside - Eigen::Vector3d(0.0, 0.0, 15.0)};
  markerOnly.marker = inFront.marker;
  const LaparoscopeFrameInfo frontAlone = renderer.Render(markerOnly, frame);
  const LaparoscopeFrameInfo hiding = renderer.Render(inFront, frame);
  EXPECT_EQ(hiding.markerPixels, frontAlone.markerPixels);
  EXPECT_LT(hiding.tipPixels, tipAlone.tipPixels - 100);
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
