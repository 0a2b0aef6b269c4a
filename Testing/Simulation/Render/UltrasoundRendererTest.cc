#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "SampleScenes.h"
#include "Simulation/Render/UltrasoundRenderer.h"
#include "Support/AllocationCounter.h"
#include "Vision/ImageBufferMat.h"
#include "Vision/ReflectorLine.h"

namespace emtrust {
namespace {

UltrasoundRenderer SampleRenderer(std::uint32_t seed = 5) {
  return UltrasoundRenderer(BScanGeometry{}, testing::SampleWaterTank(), seed);
}

// The existing reflector detector finds the tank bottom on the analytic line, across tilts and
// depths, from the left edge to the right edge.
TEST(UltrasoundRenderer, ReflectorLineFindsTheBottomOnTheAnalyticLine) {
  const UltrasoundRenderer renderer = SampleRenderer();
  Gray8Image bscan;
  for (double tilt_deg : {-15.0, -6.0, 0.0, 4.0, 12.0}) {
    for (double lift_mm : {-4.0, 0.0, 6.0}) {
      const Rigid3 pose = testing::SampleImageToPhantom(tilt_deg, lift_mm);
      renderer.Render(pose, bscan);
      const PlaneInImage truth = renderer.Truth(pose).planes.at(0);
      ASSERT_TRUE(truth.visible);
      std::string reason;
      const std::optional<ReflectorLine> line = DetectReflectorLine(
          bscan.pixels.data(), bscan.width, bscan.height, bscan.stride, {}, &reason);
      ASSERT_TRUE(line) << reason;
      for (double x : {0.0, bscan.width - 1.0}) {
        const double found =
            line->pointY_px + (x - line->pointX_px) * line->directionY / line->directionX;
        EXPECT_NEAR(found, truth.DepthAt_px(x), 1.0) << "tilt " << tilt_deg << " lift " << lift_mm;
      }
    }
  }
}

// Each wire's spot peaks at its analytic centre (the brightest pixel of the lightly smoothed
// image near it; the comet tail lies below and does not pull the peak).
TEST(UltrasoundRenderer, WireSpotsPeakAtTheAnalyticCentres) {
  const UltrasoundRenderer renderer = SampleRenderer();
  const Rigid3 pose = testing::SampleImageToPhantom(5.0, 2.0);
  Gray8Image bscan;
  renderer.Render(pose, bscan);
  cv::Mat smoothed;
  cv::GaussianBlur(AsMat(bscan), smoothed, cv::Size(), 1.0);
  const BScanTruth truth = renderer.Truth(pose);
  ASSERT_EQ(truth.wires.size(), 5u);
  for (const PointInImage& wire : truth.wires) {
    ASSERT_TRUE(wire.visible);
    const cv::Rect window(static_cast<int>(wire.x_px) - 8, static_cast<int>(wire.y_px) - 8, 17, 17);
    cv::Point peak;
    double brightest = 0.0;
    cv::minMaxLoc(smoothed(window), nullptr, &brightest, nullptr, &peak);
    EXPECT_GT(brightest, 120.0);
    EXPECT_NEAR(window.x + peak.x, wire.x_px, 1.0);
    EXPECT_NEAR(window.y + peak.y, wire.y_px, 1.0);
  }
}

TEST(UltrasoundRenderer, BeadsShowOnlyNearTheImagePlane) {
  const UltrasoundRenderer renderer = SampleRenderer();
  const Rigid3 inPlane = testing::SampleImageToPhantom(0.0, 0.0);
  Rigid3 beside = inPlane;
  beside.pretranslate(Eigen::Vector3d(0.0, 0.0, 5.0));  // 5 mm in elevation: beyond the beam
  Gray8Image bscan;
  for (const bool near : {true, false}) {
    const Rigid3& pose = near ? inPlane : beside;
    const BScanTruth truth = renderer.Truth(pose);
    renderer.Render(pose, bscan);
    const PointInImage& bead = truth.targets.at(0);
    const int value = bscan.Row(static_cast<int>(std::lround(bead.y_px)))[std::lround(bead.x_px)];
    if (near) {
      EXPECT_TRUE(bead.visible);
      EXPECT_GT(value, 150);
    } else {
      EXPECT_FALSE(bead.visible);
      EXPECT_LT(value, 150);
    }
  }
}

TEST(UltrasoundRenderer, SameSeedAndPoseSameImage) {
  const Rigid3 pose = testing::SampleImageToPhantom(3.0, 1.0);
  Gray8Image a, b, c, d;
  SampleRenderer(9).Render(pose, a);
  SampleRenderer(9).Render(pose, b);
  SampleRenderer(10).Render(pose, c);
  SampleRenderer(9).Render(testing::SampleImageToPhantom(3.0, 1.01), d);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
  EXPECT_NE(a.pixels, d.pixels);  // a moved probe sees other speckle
}

TEST(UltrasoundRenderer, ReusedImageAllocatesNothing) {
  const UltrasoundRenderer renderer = SampleRenderer();
  Gray8Image bscan;
  renderer.Render(testing::SampleImageToPhantom(0.0, 0.0), bscan);
  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 3; ++i) renderer.Render(testing::SampleImageToPhantom(i, 0.0), bscan);
  EXPECT_EQ(testing::AllocationCount(), before);
}

}  // namespace
}  // namespace emtrust
