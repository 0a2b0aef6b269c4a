#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "Simulation/Render/CylinderOutline.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "TipScene.h"
#include "Vision/VisionCorrection.h"

namespace emtrust {
namespace {

using testing::AxisError;
using testing::AxisErrorOf;
using testing::DistortedTipToTracker;
using testing::SampleTipView;
using testing::TipView;

class VisionCorrectionTest : public ::testing::Test {
 protected:
  VisionCorrectionTest()
      : camera_(CameraModel::DefaultLaparoscope()),
        renderer_(camera_, 7),
        view_(SampleTipView()),
        corrector_(camera_, view_.tipAxisBase_mm, view_.tipAxisDirection) {}

  const VisionCorrectionResult& CorrectFrame(const LaparoscopeScene& scene,
                                             const Rigid3& tipToTracker) {
    renderer_.Render(scene, frame_);
    return corrector_.Correct(frame_, view_.cameraToTracker, tipToTracker);
  }
  LaparoscopeScene TipOnly() const {
    LaparoscopeScene scene;
    scene.tip = view_.Tool();
    return scene;
  }
  // The lateral direction in Camera axes (across the axis and the line of sight).
  Eigen::Vector3d Lateral() const {
    const Eigen::Vector3d b = view_.tipToCamera * view_.tipAxisBase_mm;
    const Eigen::Vector3d d = view_.tipToCamera.linear() * view_.tipAxisDirection;
    return d.cross(b).normalized();
  }
  Eigen::Vector3d TrueDirection() const {
    return view_.tipToCamera.linear() * view_.tipAxisDirection;
  }

  CameraModel camera_;
  LaparoscopeRenderer renderer_;
  TipView view_;
  VisionCorrector corrector_;
  Rgb8Image frame_;
};

// The analytic outline's planes (CylinderOutline) against the true axis: α = 0 and d = ±r
// (eq. 8–9), so the correction is the identity.
TEST_F(VisionCorrectionTest, AnalyticOutlineGivesTheIdentity) {
  const std::optional<CylinderOutline> outline = OutlineOf(view_.Tool(), camera_);
  ASSERT_TRUE(outline);
  std::vector<ImageSegment> segments;
  for (const PixelLine& line : outline->lines) {
    // Two points on each line: u = 200 and u = 500.
    auto at = [&](double u) { return PixelPoint{u, -(line.a * u + line.c) / line.b}; };
    segments.push_back(ImageSegment{at(200.0), at(500.0)});
  }
  CameraTipAxis axis{view_.tipToCamera * view_.tipAxisBase_mm, TrueDirection()};
  EdgeSelection selection;
  SelectTipEdges(segments, camera_, axis, EdgeSelectionOptions{}, &selection);
  ASSERT_EQ(selection.status, EdgeSelectionStatus::kSelected);
  EXPECT_NEAR(selection.maxPositive_mm, 5.0, 1e-9);
  EXPECT_NEAR(selection.maxNegative_mm, -5.0, 1e-9);
  EXPECT_NEAR(selection.meanAngle_rad, 0.0, 1e-9);
  const Rigid3 correction = CorrectionInCamera(selection, axis);
  EXPECT_LT((correction.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
}

// Renderer and camera model agree: with the EM pose exact, the rendered frame's edges (Canny and
// Hough on the undistorted region, integer end points) move the tip by a fraction of a
// millimetre and turn it by a fraction of a degree.
TEST_F(VisionCorrectionTest, ExactPoseGivesANearZeroCorrection) {
  const VisionCorrectionResult& result = CorrectFrame(TipOnly(), view_.TipToTracker());
  ASSERT_TRUE(result.corrected()) << Describe(result.status);
  EXPECT_LT(result.correctionInCamera.translation().norm(), 0.3);
  EXPECT_LT(DegFromRad(RotationAngle(result.correctionInCamera)), 0.3);
  EXPECT_NEAR(corrector_.selection().width_mm, 10.0, 0.3);
}

// EM errors of a few millimetres and degrees across the line of sight, which the image sees:
// after the correction the axis is within a few tenths of the truth.
TEST_F(VisionCorrectionTest, LateralEmErrorsAreCorrected) {
  const Eigen::Vector3d r = Lateral().cross(TrueDirection()).normalized();  // rotation axis
  struct Case {
    double translation_mm;
    double rotation_deg;
  };
  for (const Case& c : {Case{3.0, 0.0}, Case{-4.0, 2.0}, Case{2.0, -3.0}, Case{6.0, 3.5}}) {
    const Rigid3 em = DistortedTipToTracker(view_, r, c.rotation_deg, c.translation_mm * Lateral());
    const AxisError before = AxisErrorOf(view_, em);
    const VisionCorrectionResult& result = CorrectFrame(TipOnly(), em);
    ASSERT_TRUE(result.corrected()) << Describe(result.status);
    const AxisError after = AxisErrorOf(view_, result.tipVisionToTracker);
    std::printf("lateral %+.1f mm %+.1f deg: angle %.2f -> %.2f deg, distance %.2f -> %.2f mm\n",
                c.translation_mm, c.rotation_deg, before.angle_deg, after.angle_deg,
                before.distance_mm, after.distance_mm);
    EXPECT_LT(after.angle_deg, 0.4);
    EXPECT_LT(after.distance_mm, 0.4);
  }
}

// Errors in every direction: the image cannot see a shift along the line of sight or a turn
// within the mean plane, but the lateral part of the error is removed, and the total does not
// grow.
TEST_F(VisionCorrectionTest, GeneralEmErrorsLoseTheirLateralPart) {
  const Eigen::Vector3d axes[] = {{1, 0, 0}, {0.3, 1, -0.2}, {-0.5, 0.4, 1}, {1, 1, 1}};
  const Eigen::Vector3d shifts[] = {{2, -1, 1}, {-1.5, 2.5, -2}, {0.5, -3, 1.5}, {-2, -1, -2}};
  for (int k = 0; k < 4; ++k) {
    const Rigid3 em = DistortedTipToTracker(view_, axes[k], 3.0, shifts[k]);
    const AxisError before = AxisErrorOf(view_, em);
    const VisionCorrectionResult& result = CorrectFrame(TipOnly(), em);
    ASSERT_TRUE(result.corrected()) << Describe(result.status);
    const AxisError after = AxisErrorOf(view_, result.tipVisionToTracker);
    std::printf(
        "general %d: angle %.2f -> %.2f deg, distance %.2f -> %.2f mm, lateral %.2f -> "
        "%.2f mm\n",
        k, before.angle_deg, after.angle_deg, before.distance_mm, after.distance_mm,
        before.lateral_mm, after.lateral_mm);
    EXPECT_LT(after.lateral_mm, 0.4);
    EXPECT_LE(after.distance_mm, before.distance_mm + 0.2);
    EXPECT_LE(after.angle_deg, before.angle_deg + 0.2);
  }
}

// Paper figure 2: the pencil's edges are found but fail the angle test; only the tip's are kept.
TEST_F(VisionCorrectionTest, DistractorPencilLinesAreRejected) {
  LaparoscopeScene scene = TipOnly();
  ToolCylinder pencil;
  const Eigen::Vector3d b = view_.tipToCamera * view_.tipAxisBase_mm;
  pencil.base_mm = b + Eigen::Vector3d(-70.0, -40.0, 25.0);
  pencil.direction = Eigen::Vector3d(0.75, 0.62, -0.1).normalized();
  pencil.length_mm = 120.0;
  pencil.diameter_mm = 7.0;
  pencil.material = ToolMaterial::Pencil();
  scene.distractor = pencil;
  const Rigid3 em = DistortedTipToTracker(view_, Eigen::Vector3d::UnitZ(), 0.0, 2.0 * Lateral());
  const VisionCorrectionResult& result = CorrectFrame(scene, em);
  ASSERT_TRUE(result.corrected()) << Describe(result.status);
  const std::optional<CylinderOutline> tipOutline = OutlineOf(view_.Tool(), camera_);
  const std::optional<CylinderOutline> pencilOutline = OutlineOf(pencil, camera_);
  auto onOutline = [&](const ImageSegment& s, const CylinderOutline& outline) {
    for (const PixelLine& line : outline.lines) {
      if (std::abs(line.SignedDistance_px(s.first.x_px, s.first.y_px)) < 2.5 &&
          std::abs(line.SignedDistance_px(s.second.x_px, s.second.y_px)) < 2.5) {
        return true;
      }
    }
    return false;
  };
  int pencilSegments = 0;
  for (const ImageSegment& s : corrector_.segments())
    pencilSegments += onOutline(s, *pencilOutline);
  EXPECT_GT(pencilSegments, 0) << "the pencil should be in the region and found";
  const EdgeSelection& selection = corrector_.selection();
  for (int k : selection.edges) {
    const ImageSegment& s =
        corrector_.segments()[std::size_t(selection.candidates[std::size_t(k)].segment)];
    EXPECT_TRUE(onOutline(s, *tipOutline));
    EXPECT_FALSE(onOutline(s, *pencilOutline));
  }
  EXPECT_LT(AxisErrorOf(view_, result.tipVisionToTracker).distance_mm, 0.4);
}

TEST_F(VisionCorrectionTest, TipOutOfViewGivesNoCorrection) {
  // The whole scene moved 150 mm to the side: neither the tip nor its prediction is in view.
  Rigid3 aside = Rigid3::Identity();
  aside.translation() = Eigen::Vector3d(0.0, 150.0, 0.0);
  LaparoscopeScene scene;
  scene.tip = view_.ToolMovedBy(aside);
  const Rigid3 em = view_.cameraToTracker * aside * view_.tipToCamera;
  const VisionCorrectionResult& result = CorrectFrame(scene, em);
  EXPECT_EQ(result.status, VisionCorrectionStatus::kTipOutOfView);
  EXPECT_STREQ(Describe(result.status), "tip out of view");
  // Behind the camera.
  aside.translation() = Eigen::Vector3d(0.0, 0.0, -200.0);
  EXPECT_EQ(
      corrector_
          .Correct(frame_, view_.cameraToTracker, view_.cameraToTracker * aside * view_.tipToCamera)
          .status,
      VisionCorrectionStatus::kTipOutOfView);
}

// A video stream of another size than the calibrated camera's (a simulator run with
// --video-size) gives no correction with the reason; it once threw, and the image thread with it.
TEST_F(VisionCorrectionTest, AFrameOfAnotherSizeGivesNoCorrectionNeverAnError) {
  Rgb8Image small;
  small.Resize(frame_.width / 2, frame_.height / 2);
  const Rigid3 em = view_.cameraToTracker * view_.tipToCamera;
  VisionCorrectionResult result;
  EXPECT_NO_THROW(result = corrector_.Correct(small, view_.cameraToTracker, em));
  EXPECT_EQ(result.status, VisionCorrectionStatus::kFrameSize);
  EXPECT_FALSE(result.corrected());
  EXPECT_STREQ(Describe(result.status), "frame size is not the calibrated camera's");
}

// A wide instrument (30 mm) in front of the tip and parallel to it hides the tip's half on one
// side along its whole length: its own edge lies on the tip's axis, so the outermost candidates
// are half a diameter apart.
TEST_F(VisionCorrectionTest, OccludedEdgeGivesNoCorrection) {
  LaparoscopeScene scene = TipOnly();
  const Eigen::Vector3d b = view_.tipToCamera * view_.tipAxisBase_mm;
  ToolCylinder occluder;
  occluder.direction = TrueDirection();
  occluder.diameter_mm = 30.0;
  // The plane through the lens and the tip's axis is tangent to the occluder: 15 mm from its axis.
  occluder.base_mm = b - 25.0 * b.normalized() + 15.0 * Lateral() - 60.0 * occluder.direction;
  occluder.length_mm = 110.0;
  scene.distractor = occluder;
  const VisionCorrectionResult& result = CorrectFrame(scene, view_.TipToTracker());
  std::printf("occluded edge: %s (width %.1f mm)\n", Describe(result.status),
              corrector_.selection().width_mm);
  EXPECT_EQ(result.status, VisionCorrectionStatus::kWidthOutOfRange);
}

// The EM sensor says straight, but the tip is bent 25° away from that axis: its edges fail the
// 5° angle test, so nothing is corrected.
TEST_F(VisionCorrectionTest, TipBentAwayGivesNoCorrection) {
  const Eigen::Vector3d b = view_.tipToCamera * view_.tipAxisBase_mm;
  Rigid3 bend = Rigid3::Identity();
  bend.linear() = Eigen::AngleAxisd(RadFromDeg(25.0), Lateral().cross(TrueDirection()).normalized())
                      .toRotationMatrix();
  bend.translation() = b - bend.linear() * b;
  LaparoscopeScene scene;
  scene.tip = view_.ToolMovedBy(bend);
  const VisionCorrectionResult& result = CorrectFrame(scene, view_.TipToTracker());
  EXPECT_FALSE(result.corrected());
  std::printf("bent away: %s\n", Describe(result.status));
}

TEST_F(VisionCorrectionTest, EmptySceneGivesNoCorrection) {
  const VisionCorrectionResult& result = CorrectFrame(LaparoscopeScene{}, view_.TipToTracker());
  EXPECT_FALSE(result.corrected());
  EXPECT_NE(result.status, VisionCorrectionStatus::kTipOutOfView);
}

TEST_F(VisionCorrectionTest, FullHdFrameIsCorrectedToo) {
  const CameraModel hd = camera_.Scaled(1920, 1080);
  LaparoscopeRenderer renderer(hd, 7);
  VisionCorrector corrector(hd, view_.tipAxisBase_mm, view_.tipAxisDirection);
  const Rigid3 em =
      DistortedTipToTracker(view_, Lateral().cross(TrueDirection()), 2.0, -3.0 * Lateral());
  renderer.Render(TipOnly(), frame_);
  const VisionCorrectionResult& result = corrector.Correct(frame_, view_.cameraToTracker, em);
  ASSERT_TRUE(result.corrected()) << Describe(result.status);
  const AxisError after = AxisErrorOf(view_, result.tipVisionToTracker);
  EXPECT_LT(after.angle_deg, 0.4);
  EXPECT_LT(after.distance_mm, 0.4);
}

}  // namespace
}  // namespace emtrust
