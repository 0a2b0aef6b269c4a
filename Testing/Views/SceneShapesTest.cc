// What the 3D view draws, as geometry (Logic/Scene/SceneShapes.h) and style (SceneStyle.h): the
// transducer's centre line against the simulator's true bending section, tube rings, the view
// pyramid against the camera model, outlines, the overview direction, the markers.
#include <gtest/gtest.h>

#include <cmath>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"
#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Simulation/World/BendingTip.h"
#include "Simulation/World/WorldConfig.h"

namespace emtrust {
namespace {

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Distance from `p` to the polyline `line`.
template <typename Points>
double DistanceToLine(const Eigen::Vector3d& p, const Points& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double t = std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[i] + t * d - p).norm());
  }
  return best;
}

Rigid3 SomePose() {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(120.0, -40.0, -900.0);
  return pose;
}

TEST(TransducerCentreLine, IsStraightAlongTheAxisWhenTheTipIsStraight) {
  const TransducerShape shape;
  const Rigid3 shaftToTracker = SomePose();
  Rigid3 tipToShaft = Rigid3::Identity();
  tipToShaft.translation() = Eigen::Vector3d(0.0, 0.0, 48.0);
  const TransducerLine line =
      TransducerCentreLine(shape, shaftToTracker, shaftToTracker * tipToShaft);
  const Eigen::Vector3d axis = shaftToTracker.linear().col(2);
  const Eigen::Vector3d start = shaftToTracker * shape.shaftAxisPoint_mm;
  EXPECT_LT((line.points[0] - (start - 300.0 * axis)).norm(), 1e-9);
  EXPECT_LT((line.points[TransducerLine::kShaftEnd] - start).norm(), 1e-9);
  EXPECT_LT((line.points[TransducerLine::kTipBase] - (start + 48.0 * axis)).norm(), 1e-9);
  EXPECT_LT((line.points.back() - (start + (48.0 + 55.0) * axis)).norm(), 1e-9);
  for (const Eigen::Vector3d& p : line.points) {
    EXPECT_LT((p - start).cross(axis).norm(), 1e-9) << "on the axis";
  }
}

// The simulator's transducer bent by its steering: the drawn line leaves the shaft along its
// axis, arrives along the tip's axis, and stays near the true constant-curvature section:
// within a millimetre up to 90° of bend, within 2 mm at the steering's extreme (both angles at
// 90°: 127°).
TEST(TransducerCentreLine, FollowsTheSimulatorsBendingSection) {
  const world::TransducerGeometry geometry = world::DefaultWorldConfig().transducer;
  const TransducerShape shape;
  const double right = kPi / 2;
  for (const world::Steering steering :
       {world::Steering{0.1, 0.0}, world::Steering{0.5, 0.0}, world::Steering{0.0, -1.0},
        world::Steering{1.2, 0.9}, world::Steering{-right, 0.0}, world::Steering{right, right}}) {
    const Rigid3 shaftToTracker = SomePose();
    const Rigid3 tipToTracker = shaftToTracker * world::TipToShaft(geometry, steering);
    const TransducerLine line = TransducerCentreLine(shape, shaftToTracker, tipToTracker);
    const auto& p = line.points;
    const Eigen::Vector3d shaftAxis = shaftToTracker.linear().col(2);
    const Eigen::Vector3d tipAxis = tipToTracker.linear().col(2);
    const int end = TransducerLine::kTipBase;
    EXPECT_LT(AngleBetween(p[2] - p[1], shaftAxis), 0.1);
    EXPECT_LT(AngleBetween(p[end] - p[end - 1], tipAxis), 0.1);
    EXPECT_LT(AngleBetween(p.back() - p[end], tipAxis), 1e-9);
    // The true axis: 10 mm straight from the shaft sensor, the 30 mm arc, 8 mm straight to b.
    const Rigid3 baseToTracker = shaftToTracker * geometry.shaftToBendBase.inverse();
    double worst_mm = 0.0;
    for (int i = 0; i <= 48; ++i) {
      const double s_mm = i;
      Eigen::Vector3d truth;
      if (s_mm <= 10.0) {
        truth = baseToTracker * Eigen::Vector3d(0.0, 0.0, s_mm - 10.0);
      } else if (s_mm <= 40.0) {
        const double f = (s_mm - 10.0) / 30.0;
        const world::Steering part{f * steering.a_rad, f * steering.b_rad};
        truth = baseToTracker * world::BendEndToBendBase(part, f * 30.0).translation();
      } else {
        const Rigid3 endToTracker = baseToTracker * world::BendEndToBendBase(steering, 30.0);
        truth = endToTracker * Eigen::Vector3d(0.0, 0.0, s_mm - 40.0);
      }
      worst_mm = std::max(worst_mm, DistanceToLine(truth, p));
    }
    const double bend_rad = std::hypot(steering.a_rad, steering.b_rad);
    EXPECT_LT(worst_mm, bend_rad <= right + 1e-9 ? 1.0 : 2.0)
        << steering.a_rad << ", " << steering.b_rad;
  }
}

TEST(TubeSurface, RingsAreRoundPerpendicularAndUntwisted) {
  std::vector<Eigen::Vector3d> centre;
  for (int k = 0; k < 12; ++k) {
    const double a = 0.15 * k;
    centre.emplace_back(50.0 * std::sin(a), 0.0, 50.0 * (1.0 - std::cos(a)));
  }
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  TubeSurface(centre.data(), int(centre.size()), 5.0, 16, &points, &normals);
  ASSERT_EQ(points.size(), centre.size() * 16);
  const std::size_t capacity = points.capacity();
  for (std::size_t k = 0; k < centre.size(); ++k) {
    const Eigen::Vector3d direction =
        (centre[std::min(k + 1, centre.size() - 1)] - centre[k == 0 ? 0 : k - 1]).normalized();
    for (int j = 0; j < 16; ++j) {
      const Eigen::Vector3d& p = points[k * 16 + j];
      const Eigen::Vector3d& n = normals[k * 16 + j];
      EXPECT_NEAR((p - centre[k]).norm(), 5.0, 1e-9);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      EXPECT_LT((p - centre[k] - 5.0 * n).norm(), 1e-9) << "outward normals";
      EXPECT_NEAR(n.dot(direction), 0.0, 1e-9);
    }
    // The line bends in the x-z plane: parallel transport keeps the rings' first normal there
    // or across it, never turning about the line.
    if (k > 0) {
      EXPECT_LT(AngleBetween(normals[k * 16], normals[(k - 1) * 16]), 0.16);
    }
  }
  TubeSurface(centre.data(), int(centre.size()), 5.0, 16, &points, &normals);
  EXPECT_EQ(points.capacity(), capacity) << "storage kept";
}

TEST(CameraFrustum, ItsCornersAreTheImagesCornersThroughTheLens) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const Frustum frustum = CameraFrustum(&camera, 100.0);
  EXPECT_EQ(frustum.apex_mm, Eigen::Vector3d::Zero());
  const double right = camera.width_px() - 0.5;
  const double bottom = camera.height_px() - 0.5;
  const PixelPoint expected[4] = {{-0.5, -0.5}, {right, -0.5}, {right, bottom}, {-0.5, bottom}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d& c = frustum.corners_mm[i];
    EXPECT_NEAR(c.z(), 100.0, 1e-12);
    const std::optional<PixelPoint> pixel = camera.Project(c.x(), c.y(), c.z());
    ASSERT_TRUE(pixel);
    EXPECT_NEAR(pixel->x_px, expected[i].x_px, 1e-6);
    EXPECT_NEAR(pixel->y_px, expected[i].y_px, 1e-6);
  }
}

TEST(CameraFrustum, WithoutACameraIsSeventyDegreesWide) {
  const Frustum frustum = CameraFrustum(nullptr, 100.0);
  const Eigen::Vector3d& topLeft = frustum.corners_mm[0];
  const Eigen::Vector3d& bottomRight = frustum.corners_mm[2];
  EXPECT_NEAR(std::atan2(bottomRight.x() - topLeft.x(), 2.0 * 100.0) * 2.0, RadFromDeg(70.0), 1e-9);
  EXPECT_NEAR((bottomRight.x() - topLeft.x()) / (bottomRight.y() - topLeft.y()), 720.0 / 576.0,
              1e-9);
  EXPECT_LT(topLeft.y(), 0.0) << "the image's top is up, OpenCV's −y";
}

TEST(ImageRectangle, EndsHalfAPixelBeyondTheFirstAndLastCentres) {
  const Box box = ImageRectangle(820, 616, Eigen::Vector3d(0.05, 0.1, 1.0));
  EXPECT_NEAR(box.min_mm.x(), -0.025, 1e-12);
  EXPECT_NEAR(box.min_mm.y(), -0.05, 1e-12);
  EXPECT_NEAR(box.max_mm.x(), 819.5 * 0.05, 1e-9);
  EXPECT_NEAR(box.max_mm.y(), 615.5 * 0.1, 1e-9);
}

TEST(OutlineSegments, SolidIsTheFourEdgesDashedHalfOfThemInDashesEndingAtTheCorners) {
  const Box box{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(40.0, 30.0, 0.0)};
  const std::vector<Eigen::Vector3d> solid = OutlineSegments(box, false, 3.0);
  ASSERT_EQ(solid.size(), 8u);
  double length = 0.0;
  for (std::size_t i = 0; i < solid.size(); i += 2) length += (solid[i + 1] - solid[i]).norm();
  EXPECT_NEAR(length, 140.0, 1e-9);
  const std::vector<Eigen::Vector3d> dashed = OutlineSegments(box, true, 3.0);
  double dashes = 0.0;
  for (std::size_t i = 0; i < dashed.size(); i += 2) {
    const double dash = (dashed[i + 1] - dashed[i]).norm();
    EXPECT_NEAR(dash, 3.0, 0.3);
    dashes += dash;
  }
  EXPECT_GT(dashes, 70.0);
  EXPECT_LT(dashes, 77.0);
  EXPECT_LT((dashed.front() - box.min_mm).norm(), 1e-12);
  EXPECT_LT((dashed.back() - box.min_mm).norm(), 1e-12) << "the last edge comes back";
}

TEST(OverviewDirection, FacesTheBScanFromTheLaparoscopesSideUpright) {
  const Rigid3 imageToTracker = SomePose();
  const Eigen::Matrix3d& image = imageToTracker.linear();
  for (const double side : {1.0, -1.0}) {
    Rigid3 cameraToTracker = Rigid3::Identity();
    cameraToTracker.translation() = imageToTracker * Eigen::Vector3d(20.0, 15.0, side * 80.0);
    const std::optional<ViewDirection> view = OverviewDirection(imageToTracker, cameraToTracker);
    ASSERT_TRUE(view);
    EXPECT_NEAR(view->forward.norm(), 1.0, 1e-12);
    EXPECT_NEAR(view->up.dot(view->forward), 0.0, 1e-12);
    EXPECT_NEAR(view->forward.dot(-side * image.col(2)), std::cos(RadFromDeg(20.0)), 1e-12);
    EXPECT_GT(view->up.dot(-image.col(1)), 0.9) << "the B-scan's rows go down the screen";
  }
}

TEST(OverviewDirection, LooksOverTheLaparoscopesShoulderWithoutABScanAndKeepsItWithNeither) {
  const Rigid3 cameraToTracker = SomePose();
  const std::optional<ViewDirection> view = OverviewDirection(std::nullopt, cameraToTracker);
  ASSERT_TRUE(view);
  const Eigen::Vector3d inCamera = cameraToTracker.linear().transpose() * view->forward;
  EXPECT_GT(inCamera.z(), 0.8) << "along the camera's view";
  EXPECT_GT(inCamera.x(), 0.0);
  EXPECT_GT(inCamera.y(), 0.0) << "from up and to the left of the image";
  EXPECT_GT((cameraToTracker.linear().transpose() * view->up).dot(-Eigen::Vector3d::UnitY()), 0.9);
  EXPECT_FALSE(OverviewDirection(std::nullopt, std::nullopt));
}

TEST(TipMarkerStyles, MarkTheFiveTipsInColoursApartFromEveryStatesColour) {
  const auto& styles = TipMarkerStyles();
  EXPECT_STREQ(styles[0].node, outputs::kTipToTracker);
  EXPECT_STREQ(styles[1].node, outputs::kTipRedundToTracker);
  EXPECT_STREQ(styles[2].node, outputs::kTipVisionToTracker);
  EXPECT_STREQ(styles[3].node, outputs::kTipFusedToTracker);
  EXPECT_STREQ(styles[4].node, scene::kTipTrueToTracker);
  const auto distance = [](int r, int g, int b, const SceneColour& c) {
    return std::abs(r - c.red) + std::abs(g - c.green) + std::abs(b - c.blue);
  };
  for (std::size_t i = 0; i < styles.size(); ++i) {
    for (const TrustState state :
         {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected, TrustState::kUnknown}) {
      const OutlineStyle s = OutlineStyleOf(state);
      EXPECT_GT(distance(s.red, s.green, s.blue, styles[i].colour), 120) << styles[i].label;
    }
    for (std::size_t j = 0; j < i; ++j) {
      const SceneColour& o = styles[j].colour;
      EXPECT_GT(distance(o.red, o.green, o.blue, styles[i].colour), 120) << styles[i].label;
      EXPECT_NE(styles[i].shape, styles[j].shape);
    }
  }
}

TEST(MarkerShown, OnlyForPosesAsRecentAsTheMeasuredTip) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(MarkerShown(10.0, 10.0));
  EXPECT_TRUE(MarkerShown(10.0 - kMarkerStaleAfter_s + 1e-6, 10.0));
  EXPECT_FALSE(MarkerShown(10.0 - kMarkerStaleAfter_s - 1e-6, 10.0));
  EXPECT_FALSE(MarkerShown(nan, 10.0));
  EXPECT_FALSE(MarkerShown(10.0, nan));
}

// A fused tip left out of a sample (it did not fit, or its σ was too large) is not shown beside
// that sample's measured tip, not even the one of the sample before.
TEST(MarkerShown, TheFusedTipOnlyForTheMeasuredTipsOwnSample) {
  const TipMarkerStyle* fused = nullptr;
  for (const TipMarkerStyle& style : TipMarkerStyles()) {
    if (std::string(style.node) == outputs::kTipFusedToTracker) fused = &style;
  }
  ASSERT_NE(fused, nullptr);
  EXPECT_TRUE(MarkerShown(10.0, 10.0, fused->staleAfter_s));
  EXPECT_FALSE(MarkerShown(10.0 - 0.025, 10.0, fused->staleAfter_s)) << "the sample before's";
}

}  // namespace
}  // namespace emtrust
