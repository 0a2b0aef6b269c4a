// The reference marker's centre in laparoscope frames: on frames of the simulator's renderer at
// known poses (alone, beside and behind the tip, through the world's telescope at several
// angles), and on synthetic noisy discs whose outline is the analytic one.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "Core/Geometry/InputError.h"
#include "Simulation/Live/WorldImaging.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "Simulation/World/Laparoscope.h"
#include "Support/AllocationCounter.h"
#include "Vision/ImageBufferMat.h"
#include "Vision/MarkerSegmenter.h"

namespace emtrust {
namespace {

constexpr double kDiameter_mm = MarkerSphere::kPassiveSphereDiameter_mm;

PixelPoint Projection(const CameraModel& camera, const Eigen::Vector3d& centre_mm) {
  return camera.UndistortedPixel({centre_mm.x() / centre_mm.z(), centre_mm.y() / centre_mm.z()});
}

double Distance_px(const PixelPoint& a, const PixelPoint& b) {
  return std::hypot(a.x_px - b.x_px, a.y_px - b.y_px);
}

// The optical projection is off by the optical tracker's noise and the calibrations: a few
// pixels. The search starts there, not at the truth.
PixelPoint Predicted(const PixelPoint& truth) { return {truth.x_px + 4.0, truth.y_px - 3.0}; }

// When EMTRUST_MARKER_PNG_DIR is set, writes the frame there (to look at it).
void MaybeWrite(const Rgb8Image& frame, const std::string& name) {
  const char* folder = std::getenv("EMTRUST_MARKER_PNG_DIR");
  if (folder == nullptr) return;
  cv::Mat bgr;
  cv::cvtColor(AsMat(frame), bgr, cv::COLOR_RGB2BGR);
  cv::imwrite(std::string(folder) + "/" + name + ".png", bgr);
}

// The renderer's silhouette is the analytic outline to 0.4 px (its README), per edge point and
// with a sign that changes around the disc; the rim's shading and the tissue behind change the
// threshold crossing by less. Averaged over the outline, the centre comes within 0.5 px.
constexpr double kRenderedBound_px = 0.5;

// Alone in front of the tissue, in PAL and HD: near and far, on the axis, 30° off it at 5 cm
// (where the disc's centroid would be ~6 px off), and in the distorted corners.
TEST(MarkerSegmenter, FindsRenderedMarkersAtTheirProjection) {
  const std::vector<Eigen::Vector3d> centres = {
      {0.0, 0.0, 55.0},    {0.0, 0.0, 195.0},   {25.0, 0.0, 43.3},   {-48.0, 34.0, 85.0},
      {60.0, -45.0, 95.0}, {90.0, 70.0, 150.0}, {-20.0, 15.0, 120.0}};
  for (const CameraModel& camera :
       {CameraModel::DefaultLaparoscope(), CameraModel::DefaultLaparoscope().Scaled(1920, 1080)}) {
    const LaparoscopeRenderer renderer(camera, 5);
    MarkerSegmenter segmenter(camera);
    Rgb8Image frame;
    double worst_px = 0.0;
    for (const Eigen::Vector3d& centre : centres) {
      LaparoscopeScene scene;
      scene.marker = MarkerSphere{centre};
      renderer.Render(scene, frame);
      const PixelPoint truth = Projection(camera, centre);
      const double radius_px = MarkerRadius_px(camera, centre, kDiameter_mm);
      const MarkerDetection& found = segmenter.Find(frame, Predicted(truth), radius_px);
      ASSERT_EQ(found.status, MarkerStatus::kFound)
          << camera.width_px() << " " << centre.transpose() << ": "
          << MarkerStatusName(found.status) << ", residual " << found.outlineResidual_px;
      const double error_px = Distance_px(found.centre, truth);
      EXPECT_LE(error_px, kRenderedBound_px) << camera.width_px() << " " << centre.transpose();
      EXPECT_NEAR(found.radius_px, radius_px, 0.1 * radius_px);
      worst_px = std::max(worst_px, error_px);
    }
    std::cout << camera.width_px() << " x " << camera.height_px() << ": worst " << worst_px
              << " px\n";
  }
}

// The simulator's own chain: the world's tip body seen by its laparoscope, placed by
// LapBodyLookingAt at several distances and telescope angles, rendered by WorldImaging (tip,
// distractor and marker). Where the marker is wholly visible it is found within the bound; where
// a tool hides part of it, it is reported partial.
TEST(MarkerSegmenter, FindsTheWorldsTipBodyMarkerThroughTheTelescope) {
  const world::WorldConfig config = world::DefaultWorldConfig();
  const world::World world(config, world::MakeScenario("freehand", config, 3, 10.0));
  const world::WorldImaging imaging(world, 3);
  const CameraModel& camera = imaging.camera();
  const LaparoscopeRenderer markerOnly(camera, 4);
  MarkerSegmenter segmenter(camera);
  Rgb8Image frame, alone;
  int found = 0, partial = 0;
  for (double telescope_deg : {-60.0, 0.0, 30.0, 90.0}) {
    for (double distance_mm : {60.0, 100.0, 170.0}) {
      world::SceneState scene = world.Scene(2.0);
      const world::WorldTruth before = world.TruthOf(scene, 2.0);
      const Eigen::Vector3d marker = before.tipBodyToTracker.translation();
      const Eigen::Vector3d tip = before.tipToTracker.translation();
      // From above the marker's side of the tip, looking a little past it.
      const Eigen::Vector3d side = (marker - tip).normalized();
      const Eigen::Vector3d eye =
          marker + distance_mm * (0.5 * side + Eigen::Vector3d(0.0, 0.0, 1.0)).normalized();
      scene.telescope_rad = RadFromDeg(telescope_deg);
      scene.lapBodyToTracker =
          world::LapBodyLookingAt(config.laparoscope, scene.telescope_rad, eye,
                                  marker + 0.15 * distance_mm * side, Eigen::Vector3d::UnitY());
      const world::WorldTruth truth = world.TruthOf(scene, 2.0);
      const Eigen::Vector3d centre = truth.cameraToTracker.inverse() * marker;
      const LaparoscopeFrameInfo info = imaging.RenderVideo(truth, frame);
      LaparoscopeScene only;
      only.marker = MarkerSphere{centre};
      const int unoccluded = markerOnly.Render(only, alone).markerPixels;
      const PixelPoint truthPixel = Projection(camera, centre);
      const MarkerDetection& result = segmenter.Find(frame, Predicted(truthPixel),
                                                     MarkerRadius_px(camera, centre, kDiameter_mm));
      const std::string label = "telescope " + std::to_string(int(telescope_deg)) + "°, " +
                                std::to_string(int(distance_mm)) + " mm";
      MaybeWrite(frame, "world_" + std::to_string(int(telescope_deg)) + "_" +
                            std::to_string(int(distance_mm)));
      ASSERT_GT(unoccluded, 50) << label;
      if (info.markerPixels == unoccluded) {
        ASSERT_EQ(result.status, MarkerStatus::kFound)
            << label << ": " << MarkerStatusName(result.status);
        EXPECT_LE(Distance_px(result.centre, truthPixel), kRenderedBound_px) << label;
        ++found;
      } else {
        EXPECT_EQ(result.status, MarkerStatus::kPartial)
            << label << ": " << info.markerPixels << " of " << unoccluded << " pixels";
        ++partial;
      }
    }
  }
  EXPECT_GE(found, 8);
  std::cout << found << " found, " << partial << " partly hidden\n";
}

LaparoscopeScene TipAndMarker(const Eigen::Vector3d& markerOffset_mm) {
  LaparoscopeScene scene;
  ToolCylinder tip;
  tip.base_mm = Eigen::Vector3d(100.0, 35.0, 100.0);
  tip.direction = Eigen::Vector3d(-1.0, -0.35, -0.15).normalized();
  tip.length_mm = 110.0;
  scene.tip = tip;
  scene.marker = MarkerSphere{tip.base_mm + 85.0 * tip.direction + markerOffset_mm};
  return scene;
}

// Beside the tip it is found; half behind the tip, or half outside the image, it is partial;
// predicted outside the frame it is out of view; with no marker nothing is plausible (the
// tip's highlight stripe is bright but no disc).
TEST(MarkerSegmenter, ReportsWhyItFoundNone) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const LaparoscopeRenderer renderer(camera, 5);
  MarkerSegmenter segmenter(camera);
  Rgb8Image frame;
  auto find = [&](const LaparoscopeScene& scene, const Eigen::Vector3d& centre) {
    renderer.Render(scene, frame);
    return segmenter.Find(frame, Predicted(Projection(camera, centre)),
                          MarkerRadius_px(camera, centre, kDiameter_mm));
  };
  const LaparoscopeScene beside = TipAndMarker({0.0, -16.0, 0.0});
  EXPECT_EQ(find(beside, beside.marker->centre_mm).status, MarkerStatus::kFound);
  const LaparoscopeScene behind = TipAndMarker({0.0, -7.0, 15.0});
  EXPECT_EQ(find(behind, behind.marker->centre_mm).status, MarkerStatus::kPartial);
  MaybeWrite(frame, "partly_behind_tip");
  LaparoscopeScene cut;
  const double z_mm = 90.0;
  const double edgeX_mm = (camera.Undistort({camera.width_px() - 8.0, camera.cy_px()})->x) * z_mm;
  cut.marker = MarkerSphere{Eigen::Vector3d(edgeX_mm, 0.0, z_mm)};
  EXPECT_EQ(find(cut, cut.marker->centre_mm).status, MarkerStatus::kPartial);
  LaparoscopeScene outside;
  outside.marker = MarkerSphere{Eigen::Vector3d(200.0, 0.0, 90.0)};
  EXPECT_EQ(find(outside, outside.marker->centre_mm).status, MarkerStatus::kOutOfView);
  LaparoscopeScene tipOnly = beside;
  tipOnly.marker.reset();
  const MarkerDetection none = find(tipOnly, beside.marker->centre_mm);
  EXPECT_EQ(none.status, MarkerStatus::kNonePlausible);
  // Straight onto the tip's highlight: bright, but a stripe, not a disc.
  const Eigen::Vector3d onTip = TipAndMarker(Eigen::Vector3d::Zero()).marker->centre_mm;
  EXPECT_NE(find(tipOnly, onTip).status, MarkerStatus::kFound);
}

// A frame of reddish tissue with Gaussian noise and the analytic image of a sphere (the pixels
// whose rays lie inside its tangent cone, 8 × 8 samples per pixel), near white with the same
// noise.
void SyntheticDisc(const CameraModel& camera, const Eigen::Vector3d& centre_mm, double noise,
                   std::mt19937& random, Rgb8Image* frame) {
  frame->Resize(camera.width_px(), camera.height_px());
  const Eigen::Vector3d axis = centre_mm.normalized();
  const double cosine = std::cos(std::asin(0.5 * kDiameter_mm / centre_mm.norm()));
  const std::optional<PixelPoint> c = camera.Project(centre_mm.x(), centre_mm.y(), centre_mm.z());
  const double reach_px = 1.5 * MarkerRadius_px(camera, centre_mm, kDiameter_mm) + 3.0;
  std::normal_distribution<double> gauss(0.0, noise);
  const double tissue[3] = {170.0, 62.0, 48.0}, marker[3] = {240.0, 238.0, 232.0};
  for (int v = 0; v < frame->height; ++v) {
    for (int u = 0; u < frame->width; ++u) {
      double inside = 0.0;
      if (std::hypot(u - c->x_px, v - c->y_px) < reach_px) {
        for (int i = 0; i < 64; ++i) {
          const std::optional<NormalisedPoint> ray =
              camera.Undistort({u - 0.4375 + 0.125 * (i % 8), v - 0.4375 + 0.125 * (i / 8)});
          inside += Eigen::Vector3d(ray->x, ray->y, 1.0).normalized().dot(axis) > cosine;
        }
        inside /= 64.0;
      }
      std::uint8_t* p = frame->Row(v) + 3 * u;
      for (int k = 0; k < 3; ++k) {
        const double value = (1.0 - inside) * tissue[k] + inside * marker[k] + gauss(random);
        p[k] = static_cast<std::uint8_t>(std::clamp(std::round(value), 0.0, 255.0));
      }
    }
  }
}

// Noise σ of 8 grey levels over an edge rising ~190 levels in a pixel moves each outline point
// by ~0.06 px, independently; over the ≥ 100 points of the outline the centre moves by well
// under 0.05 px. The bound of 0.15 px leaves room for the interpolation's own error (the disc's
// box-filtered edge is not linear where it curves).
TEST(MarkerSegmenter, FindsNoisySyntheticDiscs) {
  std::mt19937 random(17);
  const std::vector<Eigen::Vector3d> centres = {
      {0.0, 0.0, 70.0}, {30.0, -20.0, 60.0}, {-40.0, 30.0, 110.0}, {10.0, 35.0, 180.0}};
  for (const CameraModel& camera :
       {CameraModel(720, 576, 515.0, 515.0, 362.0, 285.0), CameraModel::DefaultLaparoscope()}) {
    MarkerSegmenter segmenter(camera);
    Rgb8Image frame;
    double worst_px = 0.0;
    for (const Eigen::Vector3d& centre : centres) {
      SyntheticDisc(camera, centre, 8.0, random, &frame);
      const PixelPoint truth = Projection(camera, centre);
      const MarkerDetection& found =
          segmenter.Find(frame, Predicted(truth), MarkerRadius_px(camera, centre, kDiameter_mm));
      ASSERT_EQ(found.status, MarkerStatus::kFound) << centre.transpose();
      EXPECT_LE(Distance_px(found.centre, truth), 0.15)
          << centre.transpose() << " distortion " << camera.distortion().k1;
      EXPECT_LE(found.outlineResidual_px, 0.3);
      worst_px = std::max(worst_px, Distance_px(found.centre, truth));
    }
    std::cout << "k1 " << camera.distortion().k1 << ": worst " << worst_px << " px\n";
  }
}

TEST(MarkerSegmenter, RefusesAFrameOfAnotherSize) {
  MarkerSegmenter segmenter(CameraModel::DefaultLaparoscope());
  Rgb8Image frame;
  frame.Resize(360, 288);
  EXPECT_THROW(segmenter.Find(frame, {180.0, 144.0}, 10.0), InputError);
}

// What cv::connectedComponentsWithStats allocates inside per call (after a first call).
std::size_t ConnectedComponentsAllocations() {
  cv::Mat mask(120, 120, CV_8U, cv::Scalar(0)), labels, stats, centroids;
  cv::circle(mask, {60, 60}, 30, cv::Scalar(255), -1);
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const std::size_t before = testing::AllocationCount();
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  return testing::AllocationCount() - before;
}

// Our buffers are the frame's size from the start: after the first frame, what still allocates
// is inside OpenCV's connected components (18 times a call with Debian's OpenCV 4.6).
TEST(MarkerSegmenter, AllocatesOnlyInsideOpenCvPerFrame) {
  // OpenCV's thread pool allocates as its threads happen to be scheduled (the count varied with
  // the machine's load): on one thread the count is the algorithm's own.
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const LaparoscopeRenderer renderer(camera, 5);
  MarkerSegmenter segmenter(camera);
  Rgb8Image frame;
  const LaparoscopeScene scene = TipAndMarker({0.0, -16.0, 0.0});
  renderer.Render(scene, frame);
  const PixelPoint predicted = Predicted(Projection(camera, scene.marker->centre_mm));
  const double radius_px = MarkerRadius_px(camera, scene.marker->centre_mm, kDiameter_mm);
  const std::size_t opencv = ConnectedComponentsAllocations();
  segmenter.Find(frame, predicted, radius_px);
  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 10; ++i) segmenter.Find(frame, predicted, radius_px);
  EXPECT_EQ(testing::AllocationCount() - before, 10 * opencv);
  cv::setNumThreads(threads);
}

}  // namespace
}  // namespace emtrust
