#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "Vision/PointTarget.h"

namespace emtrust {
namespace {

constexpr int kWidth = 200, kHeight = 160;

// Rayleigh speckle of the given scale with a Gaussian spot and, optionally, a bright horizontal
// line (a membrane) through the same region.
std::vector<std::uint8_t> Scan(double spotX, double spotY, double amplitude, int lineRow,
                               unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(1e-9, 1.0);
  std::vector<std::uint8_t> pixels(kWidth * kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      double value = 12.0 * std::sqrt(-2.0 * std::log(unit(random)));
      value += amplitude * std::exp(-((x - spotX) * (x - spotX) + (y - spotY) * (y - spotY)) / 4.5);
      if (lineRow >= 0 && std::abs(y - lineRow) <= 1) value += 90.0;
      pixels[y * kWidth + x] = static_cast<std::uint8_t>(std::min(255.0, value));
    }
  }
  return pixels;
}

TEST(PointTarget, FindsASpotInSpeckleToSubPixel) {
  PointTargetWorkspace workspace;
  std::string reason;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const double x = 90.0 + 0.37 * seed, y = 70.0 - 0.61 * seed;
    const std::vector<std::uint8_t> scan = Scan(x, y, 160.0, -1, seed);
    const auto spot = DetectPointTarget(scan.data(), kWidth, kHeight, kWidth, 95.0, 68.0, 20.0,
                                        PointTargetOptions{}, &reason, workspace);
    ASSERT_TRUE(spot) << reason;
    EXPECT_NEAR(spot->x_px, x, 0.5) << "seed " << seed;
    EXPECT_NEAR(spot->y_px, y, 0.5) << "seed " << seed;
  }
}

// A membrane line across the window scores lower than a spot: its surround holds line too.
TEST(PointTarget, PrefersASpotToALineThroughTheWindow) {
  PointTargetWorkspace workspace;
  std::string reason;
  const std::vector<std::uint8_t> scan = Scan(100.0, 90.0, 150.0, 75, 3);
  const auto spot = DetectPointTarget(scan.data(), kWidth, kHeight, kWidth, 100.0, 82.0, 20.0,
                                      PointTargetOptions{}, &reason, workspace);
  ASSERT_TRUE(spot) << reason;
  EXPECT_NEAR(spot->x_px, 100.0, 0.7);
  EXPECT_NEAR(spot->y_px, 90.0, 0.7);
}

TEST(PointTarget, SpeckleAloneOrAWindowOutsideTheImageIsNoTarget) {
  PointTargetWorkspace workspace;
  std::string reason;
  const std::vector<std::uint8_t> scan = Scan(0.0, 0.0, 0.0, -1, 4);
  EXPECT_FALSE(DetectPointTarget(scan.data(), kWidth, kHeight, kWidth, 100.0, 80.0, 30.0,
                                 PointTargetOptions{}, &reason, workspace));
  EXPECT_NE(reason.find("no spot"), std::string::npos) << reason;
  EXPECT_FALSE(DetectPointTarget(scan.data(), kWidth, kHeight, kWidth, 500.0, 80.0, 10.0,
                                 PointTargetOptions{}, &reason, workspace));
  EXPECT_NE(reason.find("outside"), std::string::npos) << reason;
}

}  // namespace
}  // namespace emtrust
