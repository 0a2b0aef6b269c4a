#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "Support/AllocationCounter.h"
#include "SyntheticBScan.h"
#include "Vision/ReflectorLine.h"

namespace emtrust {
namespace {

using testing::BScanSpec;
using testing::MakeBScan;
using testing::TrueDepth;

std::optional<ReflectorLine> Detect(const BScanSpec& spec, std::string* reason,
                                    const ReflectorLineOptions& options = {}) {
  const std::vector<std::uint8_t> pixels = MakeBScan(spec);
  return DetectReflectorLine(pixels.data(), spec.width, spec.height, spec.width, options, reason);
}

// y of the detected line at column x.
double DetectedDepth(const ReflectorLine& line, double x) {
  return line.pointY_px + (x - line.pointX_px) * line.directionY / line.directionX;
}

// Depths and angles across the image; the line, not the blobs above it nor the reverberation
// below it, must come back within 1 px everywhere from the left edge to the right edge.
TEST(ReflectorLine, FindsTheFirstReflectorWithinOnePixel) {
  int cases = 0;
  for (double depth : {180.0, 230.0, 280.0}) {
    for (double angle : {-20.0, -10.0, -3.0, 0.0, 3.0, 10.0, 20.0}) {
      BScanSpec spec;
      spec.depthAtCentre_px = depth;
      spec.angle_deg = angle;
      spec.seed = static_cast<unsigned>(++cases);
      std::string reason;
      const std::optional<ReflectorLine> line = Detect(spec, &reason);
      ASSERT_TRUE(line) << "depth " << depth << " angle " << angle << ": " << reason;
      EXPECT_NEAR(line->depthAtCentre_px, depth, 1.0) << "angle " << angle;
      for (double x : {0.0, spec.width - 1.0}) {
        EXPECT_NEAR(DetectedDepth(*line, x), TrueDepth(spec, x), 1.0)
            << "depth " << depth << " angle " << angle << " x " << x;
      }
      EXPECT_NEAR(std::hypot(line->directionX, line->directionY), 1.0, 1e-12);
      EXPECT_DOUBLE_EQ(line->DepthAt(spec.width - 1.0), DetectedDepth(*line, spec.width - 1.0));
      // The reflector spans the image: inliers from the first to the last sampled column.
      EXPECT_LE(line->firstInlierX_px, 8.0);
      EXPECT_GE(line->lastInlierX_px, spec.width - 12.0);
      EXPECT_GT(line->inliers, 150);  // of 205 sampled columns, a few lost to the blobs
      EXPECT_LT(line->rmsResidual_px, 1.0);
    }
  }
}

// Reverberation as bright as the echo itself: still the first from the top.
TEST(ReflectorLine, PrefersTheFirstEchoOverABrighterReverberation) {
  BScanSpec spec;
  spec.depthAtCentre_px = 200.0;
  spec.echoAmplitude = 90.0;
  spec.reverberationGain = 2.0;
  std::string reason;
  const std::optional<ReflectorLine> line = Detect(spec, &reason);
  ASSERT_TRUE(line) << reason;
  EXPECT_NEAR(line->depthAtCentre_px, 200.0, 1.0);
}

TEST(ReflectorLine, IsDeterministic) {
  BScanSpec spec;
  spec.angle_deg = 7.0;
  std::string reason;
  const std::optional<ReflectorLine> a = Detect(spec, &reason);
  const std::optional<ReflectorLine> b = Detect(spec, &reason);
  ASSERT_TRUE(a && b) << reason;
  EXPECT_EQ(a->depthAtCentre_px, b->depthAtCentre_px);
  EXPECT_EQ(a->inliers, b->inliers);
}

TEST(ReflectorLine, SpeckleAloneHasNoBrightPixels) {
  BScanSpec spec;
  spec.echoAmplitude = 0.0;
  std::string reason;
  EXPECT_FALSE(Detect(spec, &reason));
  EXPECT_EQ(reason.rfind("no bright pixels", 0), 0u) << reason;
}

TEST(ReflectorLine, BlackAndFlatImagesHaveNoBrightPixels) {
  for (std::uint8_t value : {0, 200}) {
    const std::vector<std::uint8_t> pixels(64 * 48, value);
    std::string reason;
    EXPECT_FALSE(DetectReflectorLine(pixels.data(), 64, 48, 64, {}, &reason));
    EXPECT_EQ(reason.rfind("no bright pixels", 0), 0u) << int(value) << ": " << reason;
  }
}

TEST(ReflectorLine, BlobsAloneAreTooFewInliers) {
  BScanSpec spec;
  spec.echoAmplitude = 0.0;
  spec.blobs = 0;
  std::vector<std::uint8_t> pixels = MakeBScan(spec);
  // Six 5x5 squares on a diagonal: bright, but each only two sampled columns wide.
  for (int b = 0; b < 6; ++b) {
    for (int y = 0; y < 5; ++y) {
      for (int x = 0; x < 5; ++x) pixels[(100 + 60 * b + y) * spec.width + 90 + 120 * b + x] = 220;
    }
  }
  std::string reason;
  EXPECT_FALSE(
      DetectReflectorLine(pixels.data(), spec.width, spec.height, spec.width, {}, &reason));
  EXPECT_EQ(reason.rfind("too few inliers", 0), 0u) << reason;
}

TEST(ReflectorLine, RejectsASteepLine) {
  BScanSpec spec;
  spec.width = 400;
  spec.depthAtCentre_px = 300.0;
  spec.angle_deg = 35.0;
  spec.blobs = 0;
  std::string reason;
  EXPECT_FALSE(Detect(spec, &reason));
  EXPECT_EQ(reason.rfind("line too steep", 0), 0u) << reason;
  ReflectorLineOptions lenient;
  lenient.maximumAngle_deg = 40.0;
  const std::optional<ReflectorLine> line = Detect(spec, &reason, lenient);
  ASSERT_TRUE(line) << reason;
  EXPECT_NEAR(line->depthAtCentre_px, 300.0, 1.0);
}

TEST(ReflectorLine, RejectsInvalidInput) {
  std::string reason;
  EXPECT_FALSE(DetectReflectorLine(nullptr, 10, 10, 10, {}, &reason));
  EXPECT_EQ(reason.rfind("invalid image", 0), 0u) << reason;
  const std::vector<std::uint8_t> pixels(100, 0);
  EXPECT_FALSE(DetectReflectorLine(pixels.data(), 10, 10, 9, {}, &reason));
  ReflectorLineOptions options;
  options.columnStep_px = 0;
  EXPECT_FALSE(DetectReflectorLine(pixels.data(), 10, 10, 10, options, &reason));
  EXPECT_EQ(reason.rfind("invalid options", 0), 0u) << reason;
}

// With a workspace, frames after the first allocate nothing.
TEST(ReflectorLine, AllocatesNothingAfterWarmUp) {
  const BScanSpec spec;
  const std::vector<std::uint8_t> pixels = MakeBScan(spec);
  ReflectorLineWorkspace workspace;
  std::string reason;
  ASSERT_TRUE(DetectReflectorLine(pixels.data(), spec.width, spec.height, spec.width, {}, &reason,
                                  workspace));
  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 5; ++i) {
    DetectReflectorLine(pixels.data(), spec.width, spec.height, spec.width, {}, &reason, workspace);
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
}

}  // namespace
}  // namespace emtrust
