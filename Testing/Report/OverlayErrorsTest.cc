// Table 3's overlay errors (paper eq. 10–11) against a synthetic camera with a known marker:
// noise-free cases derived by hand, the distance window, the statistics, the JSON and CSV.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Core/Geometry/InputError.h"
#include "Report/OverlayErrors.h"
#include "Support/AllocationCounter.h"

namespace emtrust {
namespace {

constexpr double kExact = 1e-9;

// No distortion; square pixels unless a test gives other focal lengths.
CameraModel Camera(double fx_px = 600.0, double fy_px = 600.0) {
  return CameraModel(640, 480, fx_px, fy_px, 320.0, 240.0);
}

// A camera somewhere in the tracker's space, so that eq. 10's transformation matters.
Rigid3 CameraToTracker() {
  Rigid3 pose = Rigid3::Identity();
  pose.translate(Eigen::Vector3d(-120.0, 340.0, -1500.0));
  pose.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()));
  return pose;
}

// A frame whose marker lies at `markerInCamera_mm` and whose estimators place it at
// `estimatesInCamera_mm`, given in Camera coordinates and handed over in Tracker ones.
OverlayFrame FrameInCamera(const Eigen::Vector3d& markerInCamera_mm,
                           const std::vector<Eigen::Vector3d>& estimatesInCamera_mm) {
  OverlayFrame frame;
  frame.cameraToTracker = CameraToTracker();
  frame.markerInTracker_mm = frame.cameraToTracker * markerInCamera_mm;
  for (const Eigen::Vector3d& e : estimatesInCamera_mm) {
    frame.estimatesInTracker_mm.push_back(frame.cameraToTracker * e);
  }
  return frame;
}

OverlayFrameErrors Compute(const CameraModel& camera, const OverlayFrame& frame) {
  OverlayFrameErrors errors;
  ComputeOverlayErrors(camera, frame, OverlayDistanceRange{}, &errors);
  return errors;
}

// On the optical axis, an estimate e mm to the side in the plane through the marker
// perpendicular to the axis is off by exactly e, in any direction; the marker's own position
// (ProjectedOT without segmentation) by zero.
TEST(OverlayErrors, LateralOffsetOnTheAxisIsItsDistance) {
  const Eigen::Vector3d marker(0.0, 0.0, 100.0);
  const double e_mm = 3.5;
  std::vector<Eigen::Vector3d> estimates = {marker};
  for (double angle_rad : {0.0, 0.4, 1.9, 3.0, -2.2}) {
    estimates.push_back(marker +
                        e_mm * Eigen::Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0));
  }
  const OverlayFrameErrors errors = Compute(Camera(), FrameInCamera(marker, estimates));
  ASSERT_EQ(errors.status, OverlayFrameStatus::kAccepted);
  EXPECT_EQ(errors.markerSource, MarkerImageSource::kProjected);
  EXPECT_NEAR(errors.markerImage.x_px, 320.0, kExact);
  EXPECT_NEAR(errors.markerImage.y_px, 240.0, kExact);
  EXPECT_NEAR(errors.scale.distance_mm, 100.0, kExact);
  EXPECT_NEAR(errors.scale.distance_px, 600.0, kExact);  // d̂ = f on the axis
  EXPECT_NEAR(errors.error_mm[0], 0.0, kExact);
  for (std::size_t i = 1; i < estimates.size(); ++i) EXPECT_NEAR(errors.error_mm[i], e_mm, kExact);
}

// Off the axis with square pixels, d / d̂ = Z / f, so a lateral offset in the plane Z = const
// is again its own length; an offset along the axis shows only as its projection.
TEST(OverlayErrors, LateralOffsetOffTheAxisIsItsDistanceForSquarePixels) {
  const Eigen::Vector3d marker(30.0, 40.0, 120.0);  // d = 130 mm
  const std::vector<Eigen::Vector3d> estimates = {marker + Eigen::Vector3d(6.0, 0.0, 0.0),
                                                  marker + Eigen::Vector3d(-2.4, 3.2, 0.0),
                                                  marker * 1.25};  // on the marker's ray
  const OverlayFrameErrors errors = Compute(Camera(), FrameInCamera(marker, estimates));
  ASSERT_EQ(errors.status, OverlayFrameStatus::kAccepted);
  EXPECT_NEAR(errors.scale.distance_mm, 130.0, kExact);
  // d̂x = 600 · 30/120 = 150, d̂y = 600 · 40/120 = 200: d̂ = √(150² + 200² + 600²) = 650.
  EXPECT_NEAR(errors.scale.distance_px, 650.0, kExact);
  EXPECT_NEAR(errors.scale.mmPerPixel(), 0.2, kExact);
  EXPECT_NEAR(errors.error_mm[0], 6.0, kExact);
  EXPECT_NEAR(errors.error_mm[1], 4.0, kExact);
  EXPECT_NEAR(errors.error_mm[2], 0.0, kExact);
}

// Non-square pixels, eq. 11 by hand: fx = 600, fy = 500, f̂ = 550; the marker at (30, 40, 120)
// projects d̂x = 150, d̂y = 500 · 40/120 = 500/3 from the principal point. An estimate 6 mm
// along x lies 600 · 6/120 = 30 px away, one 6 mm along y 500 · 6/120 = 25 px.
TEST(OverlayErrors, NonSquarePixelsUseTheMeanFocalLength) {
  const Eigen::Vector3d marker(30.0, 40.0, 120.0);
  const std::vector<Eigen::Vector3d> estimates = {marker + Eigen::Vector3d(6.0, 0.0, 0.0),
                                                  marker + Eigen::Vector3d(0.0, 6.0, 0.0)};
  const OverlayFrameErrors errors = Compute(Camera(600.0, 500.0), FrameInCamera(marker, estimates));
  ASSERT_EQ(errors.status, OverlayFrameStatus::kAccepted);
  const double dHat_px = std::sqrt(150.0 * 150.0 + (500.0 / 3.0) * (500.0 / 3.0) + 550.0 * 550.0);
  EXPECT_NEAR(errors.scale.distance_px, dHat_px, kExact);
  EXPECT_NEAR(errors.error_mm[0], 30.0 * 130.0 / dHat_px, kExact);
  EXPECT_NEAR(errors.error_mm[1], 25.0 * 130.0 / dHat_px, kExact);
}

// A segmented marker replaces the projection as the reference, for ProjectedOT too.
TEST(OverlayErrors, SegmentedMarkerIsTheReference) {
  const Eigen::Vector3d marker(30.0, 40.0, 120.0);  // projects to (470, 440), 0.2 mm per px
  OverlayFrame frame = FrameInCamera(marker, {marker, marker + Eigen::Vector3d(0.6, 0.8, 0.0)});
  frame.segmentedMarker = PixelPoint{473.0, 444.0};  // 5 px away from both
  const OverlayFrameErrors errors = Compute(Camera(), frame);
  ASSERT_EQ(errors.status, OverlayFrameStatus::kAccepted);
  EXPECT_EQ(errors.markerSource, MarkerImageSource::kSegmented);
  EXPECT_NEAR(errors.error_mm[0], 1.0, kExact);
  EXPECT_NEAR(errors.error_mm[1], 0.0, kExact);
}

// The paper's window of 5–20 cm (within a micrometre of either end); behind the camera and outside
// the image (through the lens model) do not count either.
TEST(OverlayErrors, FramesOutsideTheWindowAreRejected) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const struct {
    Eigen::Vector3d marker;
    OverlayFrameStatus status;
  } cases[] = {
      {{0.0, 0.0, 50.001}, OverlayFrameStatus::kAccepted},
      {{0.0, 0.0, 199.999}, OverlayFrameStatus::kAccepted},
      {{0.0, 0.0, 49.999}, OverlayFrameStatus::kTooNear},
      {{0.0, 0.0, 200.001}, OverlayFrameStatus::kTooFar},
      {{30.0, 40.0, 20.0}, OverlayFrameStatus::kOutOfView},  // x' = 1.5: beyond the image edge
      {{20.0, 0.0, 45.0}, OverlayFrameStatus::kTooNear},     // d = 49.2 mm
      {{0.0, 0.0, -100.0}, OverlayFrameStatus::kBehindCamera},
  };
  OverlayErrorTable table({"Undistorted"}, {"ProjectedOT"});
  int accepted = 0;
  for (const auto& c : cases) {
    const OverlayFrameErrors errors = Compute(camera, FrameInCamera(c.marker, {c.marker}));
    EXPECT_EQ(errors.status, c.status)
        << c.marker.transpose() << ": " << OverlayFrameStatusName(errors.status);
    EXPECT_EQ(std::isnan(errors.error_mm[0]), c.status != OverlayFrameStatus::kAccepted);
    table.Add(0, errors);
    accepted += c.status == OverlayFrameStatus::kAccepted;
  }
  EXPECT_EQ(table.At(0, 0).samples(), accepted);
}

// An estimate behind the camera has no projection: NaN, and not counted.
TEST(OverlayErrors, EstimateBehindTheCameraIsNotCounted) {
  const Eigen::Vector3d marker(0.0, 0.0, 100.0);
  const OverlayFrameErrors errors =
      Compute(Camera(), FrameInCamera(marker, {marker, Eigen::Vector3d(0.0, 0.0, -5.0)}));
  ASSERT_EQ(errors.status, OverlayFrameStatus::kAccepted);
  EXPECT_TRUE(std::isnan(errors.error_mm[1]));
  OverlayErrorTable table({"Undistorted"}, {"ProjectedOT", "ProjectedEMT"});
  table.Add(0, errors);
  EXPECT_EQ(table.At(0, 0).samples(), 1);
  EXPECT_EQ(table.At(0, 1).samples(), 0);
}

// Errors 1, 2, 3, 4, 10: mean 4, population SD √((9 + 4 + 1 + 0 + 36) / 5) = √10,
// RMS √((1 + 4 + 9 + 16 + 100) / 5) = √26.
TEST(OverlayStatistics, FiguresByHand) {
  OverlayStatistics s;
  EXPECT_TRUE(std::isnan(s.mean_mm()));
  for (double e : {3.0, 1.0, 10.0, 2.0, 4.0}) s.Add(e);
  EXPECT_EQ(s.samples(), 5);
  EXPECT_EQ(s.min_mm(), 1.0);
  EXPECT_EQ(s.max_mm(), 10.0);
  EXPECT_NEAR(s.mean_mm(), 4.0, 1e-12);
  EXPECT_NEAR(s.sd_mm(), std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(s.rms_mm(), std::sqrt(26.0), 1e-12);
}

OverlayErrorTable SampleTable() {
  OverlayErrorTable table({"Undistorted", "Distorted"}, {"ProjectedOT", "ProjectedEMT"});
  for (double e : {1.0, 3.0}) table.Add(0, 0, e);
  table.Add(0, 1, 2.0);
  for (double e : {0.5, 0.5, 2.0}) table.Add(1, 1, e);
  return table;
}

TEST(OverlayErrorTable, JsonLayout) {
  const nlohmann::json expected = nlohmann::json::parse(R"({
    "Undistorted": {
      "ProjectedOT": {"Samples": 2, "Min": 1.0, "Mean": 2.0, "SD": 1.0, "RMS": 2.23606797749979,
                      "Max": 3.0},
      "ProjectedEMT": {"Samples": 1, "Min": 2.0, "Mean": 2.0, "SD": 0.0, "RMS": 2.0, "Max": 2.0}},
    "Distorted": {
      "ProjectedOT": {"Samples": 0, "Min": null, "Mean": null, "SD": null, "RMS": null,
                      "Max": null},
      "ProjectedEMT": {"Samples": 3, "Min": 0.5, "Mean": 1.0, "SD": 0.7071067811865476,
                       "RMS": 1.224744871391589, "Max": 2.0}}})");
  const nlohmann::json json = SampleTable().ToJson();
  ASSERT_EQ(json.size(), expected.size());
  for (const auto& [group, estimators] : expected.items()) {
    ASSERT_EQ(json.at(group).size(), estimators.size()) << group;
    for (const auto& [estimator, figures] : estimators.items()) {
      const nlohmann::json& got = json.at(group).at(estimator);
      ASSERT_EQ(got.size(), figures.size()) << group << " " << estimator;
      for (const auto& [key, value] : figures.items()) {
        if (value.is_null()) {
          EXPECT_TRUE(got.at(key).is_null()) << group << " " << estimator << " " << key;
        } else {
          EXPECT_NEAR(got.at(key).get<double>(), value.get<double>(), 1e-12)
              << group << " " << estimator << " " << key;
        }
      }
    }
  }
}

TEST(OverlayErrorTable, CsvHasOneRowPerGroupAndEstimator) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("emtrust_overlay_" + std::to_string(getpid()) + ".csv");
  WriteOverlayCsv(SampleTable(), path.string());
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  std::filesystem::remove(path);
  EXPECT_EQ(text.str(),
            "Group,Estimator,Samples,Min_mm,Mean_mm,SD_mm,RMS_mm,Max_mm\n"
            "Undistorted,ProjectedOT,2,1,2,1,2.23606797749979,3\n"
            "Undistorted,ProjectedEMT,1,2,2,0,2,2\n"
            "Distorted,ProjectedOT,0,,,,,\n"
            "Distorted,ProjectedEMT,3,0.5,1,0.7071067811865476,1.224744871391589,2\n");
  EXPECT_THROW(WriteOverlayCsv(SampleTable(), "/nonexistent/folder/overlay.csv"), InputError);
}

TEST(OverlayErrorTable, BadNamesAndSizesAreRefused) {
  EXPECT_THROW(OverlayErrorTable({}, {"ProjectedOT"}), InputError);
  EXPECT_THROW(OverlayErrorTable({"Undistorted"}, {"ProjectedOT", "ProjectedOT"}), InputError);
  EXPECT_THROW(OverlayErrorTable({"Un,distorted"}, {"ProjectedOT"}), InputError);
  OverlayErrorTable table({"Undistorted", "Distorted"}, {"ProjectedOT", "ProjectedEMT"});
  EXPECT_EQ(table.GroupIndex("Distorted"), 1);
  EXPECT_EQ(table.EstimatorIndex("VisionCorrection"), std::nullopt);
  const Eigen::Vector3d marker(0.0, 0.0, 100.0);
  EXPECT_THROW(table.Add(0, Compute(Camera(), FrameInCamera(marker, {marker}))), InputError);
}

// Once the frame's result has held the estimates, computing and adding allocate nothing.
TEST(OverlayErrorTable, FramesAllocateNothing) {
  const CameraModel camera = Camera();
  const Eigen::Vector3d marker(10.0, -5.0, 90.0);
  const OverlayFrame frame =
      FrameInCamera(marker, {marker, marker + Eigen::Vector3d(1, 2, 0), marker * 1.1});
  OverlayErrorTable table({"Undistorted", "Distorted"},
                          {"ProjectedOT", "ProjectedEMT", "RedundancyCorrection"});
  OverlayFrameErrors errors;
  ComputeOverlayErrors(camera, frame, {}, &errors);
  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 10; ++i) {
    ComputeOverlayErrors(camera, frame, {}, &errors);
    table.Add(i % 2, errors);
  }
  EXPECT_EQ(testing::AllocationCount(), before);
  EXPECT_EQ(table.At(1, 2).samples(), 5);
}

}  // namespace
}  // namespace emtrust
