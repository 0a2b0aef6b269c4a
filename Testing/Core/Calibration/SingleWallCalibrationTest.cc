#include <gtest/gtest.h>

#include <cmath>

#include "Core/Calibration/SingleWallCalibration.h"
#include "Core/Geometry/InputError.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSingleWall.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::SingleWallSetup;

constexpr TrackerNoise kNoNoise{0.0, 0.0};

// The largest distance between where two calibrations put the image's corners, in Tip (mm).
double CornerError_mm(const ScaledImagePose& a, const ScaledImagePose& b,
                      const Eigen::Vector2d& size) {
  double largest = 0.0;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(size.x(), 0), Eigen::Vector2d(0, size.y()), size}) {
    largest = std::max(largest, (a.PixelToTip(corner) - b.PixelToTip(corner)).norm());
  }
  return largest;
}

TEST(SingleWallCalibration, LinearStartIsExactWithoutNoise) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Random random(seed);
    const SingleWallSetup setup = SingleWallSetup::Make(random);
    std::string reason;
    const auto start =
        InitialiseSingleWall(setup.Observations(random, 40, 1, kNoNoise, 0.0), &reason);
    ASSERT_TRUE(start) << reason;
    EXPECT_TRUE(PosesNear(start->image.imageToTip, setup.truth.imageToTip, 1e-7, 1e-9))
        << "seed " << seed;
    EXPECT_NEAR(start->image.spacing_mm.x(), setup.truth.spacing_mm.x(), 1e-11);
    EXPECT_NEAR(start->image.spacing_mm.y(), setup.truth.spacing_mm.y(), 1e-11);
    // The wall up to the sign of (n, d), which describe the same plane.
    const double sign = start->wall.normal.dot(setup.wall.normal) < 0 ? -1.0 : 1.0;
    EXPECT_LT((sign * start->wall.normal - setup.wall.normal).norm(), 1e-9);
    EXPECT_NEAR(sign * start->wall.distance_mm, setup.wall.distance_mm, 1e-7);
  }
}

TEST(SingleWallCalibration, RecoversTheTruthWithoutNoise) {
  Random random(7);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  const SingleWallResult result =
      CalibrateSingleWall(setup.Observations(random, 40, 1, kNoNoise, 0.0), setup.imageSize_px);
  EXPECT_TRUE(PosesNear(result.image.imageToTip, setup.truth.imageToTip, 1e-9, 1e-9));
  EXPECT_NEAR(result.image.spacing_mm.x(), setup.truth.spacing_mm.x(), 1e-12);
  EXPECT_NEAR(result.image.spacing_mm.y(), setup.truth.spacing_mm.y(), 1e-12);
  EXPECT_LT(result.residualRms_mm, 1e-9);
  EXPECT_EQ(result.inliers, 40);
}

// With the paper's EM noise on the probe poses and half a pixel on the lines, 40 views held
// for 10 frames each: the corners land within 4 sigma of the uncertainty the fit itself
// reports, and the residuals match the noise put in: 1.4 mm RMS (3D) is 1.4/√3 mm along the
// normal, plus the 0.5° orientation error times the lever arm of the image points (tens of mm).
TEST(SingleWallCalibration, NoisyResultIsWithinItsOwnUncertainty) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Random random(seed);
    const SingleWallSetup setup = SingleWallSetup::Make(random);
    const SingleWallResult result = CalibrateSingleWall(
        setup.Observations(random, 40, 10, kPaperEmNoise, 0.5), setup.imageSize_px);
    const double error_mm = CornerError_mm(result.image, setup.truth, setup.imageSize_px);
    EXPECT_LT(error_mm, 4.0 * result.cornerUncertainty_mm) << "seed " << seed;
    EXPECT_LT(result.cornerUncertainty_mm, 2.0);
    EXPECT_GT(result.residualRms_mm, 0.5 * kPaperEmNoise.position_mm / std::sqrt(3.0));
    EXPECT_LT(result.residualRms_mm, 2.0);
  }
}

TEST(SingleWallCalibration, WrongLinesAreDroppedAsOutliers) {
  Random random(3);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  std::vector<SingleWallObservation> observations =
      setup.Observations(random, 60, 5, kPaperEmNoise, 0.5);
  // Every tenth line is the reverberation at twice the depth instead of the wall.
  for (std::size_t i = 0; i < observations.size(); i += 10) {
    observations[i].first_px.y() *= 2.0;
    observations[i].last_px.y() *= 2.0;
  }
  const SingleWallResult result = CalibrateSingleWall(observations, setup.imageSize_px);
  for (std::size_t i = 0; i < observations.size(); i += 10) EXPECT_FALSE(result.inlier[i]) << i;
  EXPECT_LE(result.inliers, 270);
  EXPECT_LT(CornerError_mm(result.image, setup.truth, setup.imageSize_px),
            4.0 * result.cornerUncertainty_mm);
}

TEST(SingleWallCalibration, RefusesFewerThanFortyObservations) {
  Random random(1);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  EXPECT_THROW(
      CalibrateSingleWall(setup.Observations(random, 39, 1, kNoNoise, 0.0), setup.imageSize_px),
      InputError);
}

// The probe only translated (the WaterTankBottomTranslation recordings): the wall seen from
// one direction cannot separate the rotation of the image from its scaling.
TEST(SingleWallCalibration, RefusesTranslationOnly) {
  Random random(2);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  std::vector<SingleWallObservation> observations;
  testing::WallView view;
  for (int i = 0; i < 50; ++i) {
    view.depthFraction = 0.3 + 0.01 * i;
    view.offset_mm = Eigen::Vector2d(i, -i);
    const Rigid3 pose = setup.TipToReference(view);
    const auto line = setup.TrueLine(pose);
    ASSERT_TRUE(line);
    observations.push_back({pose, line->first, line->second});
  }
  try {
    CalibrateSingleWall(observations, setup.imageSize_px);
    FAIL() << "calibrated from translations only";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("orientations"), std::string::npos) << error.what();
  }
}

// Turning the probe about the wall normal and tilting it only elevationally leaves the line
// angle fixed: the rotation spread is large, but the image's in-plane rotation against its
// pixel scaling is not determined.
TEST(SingleWallCalibration, RefusesViewsThatAllShowTheSameLineAngle) {
  Random random(4);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  std::vector<SingleWallObservation> observations;
  std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
  while (observations.size() < 50) {
    testing::WallView view = SingleWallSetup::RandomView(random);
    view.lineAngle_rad = 0.0;
    view.tilt_rad = 0.0;
    const Rigid3 pose = setup.TipToReference(view);
    const auto line = setup.TrueLine(pose);
    if (line) observations.push_back({pose, line->first, line->second});
  }
  EXPECT_THROW(CalibrateSingleWall(observations, setup.imageSize_px), InputError);
}

TEST(ScaledImagePose, MatrixRoundTripAndRejectsShear) {
  Random random(5);
  const SingleWallSetup setup = SingleWallSetup::Make(random);
  const ScaledImagePose back = ScaledImagePose::FromMatrix(setup.truth.Matrix(), "test");
  EXPECT_TRUE(PosesNear(back.imageToTip, setup.truth.imageToTip, 1e-12, 1e-12));
  EXPECT_NEAR(back.spacing_mm.x(), setup.truth.spacing_mm.x(), 1e-15);
  EXPECT_NEAR(back.spacing_mm.y(), setup.truth.spacing_mm.y(), 1e-15);
  Eigen::Matrix4d sheared = setup.truth.Matrix();
  sheared(0, 1) += 0.05;
  EXPECT_THROW(ScaledImagePose::FromMatrix(sheared, "test"), InputError);
  Eigen::Matrix4d withNan = setup.truth.Matrix();
  withNan(2, 3) = std::nan("");
  EXPECT_THROW(ScaledImagePose::FromMatrix(withNan, "test"), InputError);
}

}  // namespace
}  // namespace emtrust
