#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Vision/BScanOverlay.h"

namespace emtrust {
namespace {

constexpr OutlineStyle kGreen{0, 200, 0, false};

int OutlinePixels(const Rgb8Image& frame) {
  int count = 0;
  for (int y = 0; y < frame.height; ++y) {
    const std::uint8_t* row = frame.Row(y);
    for (int x = 0; x < frame.width; ++x) {
      count += row[3 * x] == kGreen.red && row[3 * x + 1] == kGreen.green && row[3 * x + 2] == 0;
    }
  }
  return count;
}

struct Drawing {
  std::vector<std::uint8_t> bscan = std::vector<std::uint8_t>(200 * 100, 128);
  Rgb8Image frame;
  Drawing() {
    frame.Resize(720, 576);
    std::fill(frame.pixels.begin(), frame.pixels.end(), std::uint8_t(255));
  }
  void Draw(const Rigid3& imageToCamera) {
    BScanOverlay overlay(CameraModel::DefaultLaparoscope());
    overlay.Draw(GrayView{bscan.data(), 200, 100}, Eigen::Vector2d(0.2, 0.2), imageToCamera, kGreen,
                 &frame);
  }
};

// A 40 × 20 mm B-scan 100 mm ahead, facing the camera: its whole outline is drawn, 3 px wide.
TEST(BScanOverlay, ABScanInViewIsOutlinedAllAround) {
  Drawing drawing;
  drawing.Draw(Rigid3(Eigen::Translation3d(-20.0, -10.0, 100.0)));
  const double perimeter_px = 2.0 * (40.0 + 20.0) * 515.0 / 100.0;
  EXPECT_GT(OutlinePixels(drawing.frame), 2.5 * perimeter_px);
  EXPECT_LT(OutlinePixels(drawing.frame), 3.5 * perimeter_px);
}

// A B-scan that starts 0.8 mm in front of the camera, nearly along its axis: its near corners
// are beyond the lens model (normalised radius 25) and the next row of its mesh projects
// millions of pixels away (this stalled the bridge for tens of seconds, stepping dot by
// dot along edges outside the frame). Only the part in the frame is drawn: no more outline than
// its four edges across the frame could leave.
TEST(BScanOverlay, ABScanReachingPastTheCameraIsDrawnOnlyInsideTheFrame) {
  Drawing drawing;
  Rigid3 imageToCamera = Rigid3::Identity();
  imageToCamera.linear() = Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  imageToCamera.translation() = Eigen::Vector3d(-20.0, 0.0, 0.8);
  drawing.Draw(imageToCamera);
  const int drawn = OutlinePixels(drawing.frame);
  EXPECT_GT(drawn, 0);
  EXPECT_LT(drawn, 4 * 3 * std::hypot(720, 576));
}

}  // namespace
}  // namespace emtrust
