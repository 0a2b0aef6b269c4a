#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "BoardRenderer.h"
#include "Core/Geometry/InputError.h"
#include "Simulation/World/Laparoscope.h"
#include "Simulation/World/WorldConfig.h"
#include "Vision/CameraCalibration.h"
#include "Vision/TelescopeRotation.h"

namespace emtrust {
namespace {

using testing::BoardRenderer;
using testing::BoardView;

class CameraCalibrationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    truth_ = new CameraModel(CameraModel::DefaultLaparoscope());
    renderer_ = new BoardRenderer(*truth_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete truth_;
  }
  std::vector<std::vector<cv::Point2f>> Detect(const std::vector<Rigid3>& poses) const {
    std::vector<std::vector<cv::Point2f>> views;
    for (const Rigid3& pose : poses) {
      auto found = FindBoard(renderer_->Render(board_, pose), board_);
      EXPECT_TRUE(found);
      if (found) views.push_back(*found);
    }
    return views;
  }

  static CameraModel* truth_;
  static BoardRenderer* renderer_;
  CalibrationBoard board_;
};
CameraModel* CameraCalibrationTest::truth_ = nullptr;
BoardRenderer* CameraCalibrationTest::renderer_ = nullptr;

// Rendered views with the default laparoscope's intrinsics and barrel distortion come back to a
// fraction of a pixel (corner localisation on antialiased squares is ~0.05 px), and
// CameraToLapBody from exact optical poses to a fraction of a millimetre.
TEST_F(CameraCalibrationTest, RecoversIntrinsicsAndCameraToLapBody) {
  std::vector<Rigid3> poses;
  for (int k = 0; k < 10; ++k) poses.push_back(BoardView(k));
  const auto views = Detect(poses);
  ASSERT_EQ(views.size(), poses.size());
  const CameraIntrinsicsResult result =
      CalibrateIntrinsics(views, board_, truth_->width_px(), truth_->height_px());
  std::printf(
      "reprojection RMS %.3f px; f %.2f %.2f (515), c %.2f %.2f (362, 285), k1 %.4f "
      "(-0.28), k2 %.4f (0.09)\n",
      result.reprojectionRms_px, result.camera.fx_px(), result.camera.fy_px(),
      result.camera.cx_px(), result.camera.cy_px(), result.camera.distortion().k1,
      result.camera.distortion().k2);
  EXPECT_LT(result.reprojectionRms_px, 0.15);
  EXPECT_NEAR(result.camera.fx_px(), truth_->fx_px(), 1.5);
  EXPECT_NEAR(result.camera.fy_px(), truth_->fy_px(), 1.5);
  EXPECT_NEAR(result.camera.cx_px(), truth_->cx_px(), 1.5);
  EXPECT_NEAR(result.camera.cy_px(), truth_->cy_px(), 1.5);
  EXPECT_NEAR(result.camera.distortion().k1, truth_->distortion().k1, 0.01);
  EXPECT_NEAR(result.camera.distortion().k2, truth_->distortion().k2, 0.02);

  const world::WorldConfig world = world::DefaultWorldConfig();
  Rigid3 boardToTracker = Rigid3::Identity();
  boardToTracker.linear() =
      Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix();
  boardToTracker.translation() = Eigen::Vector3d(100.0, -50.0, -1300.0);
  std::vector<Rigid3> lapBodyToTracker;
  for (const Rigid3& boardToCamera : poses) {
    lapBodyToTracker.push_back(boardToTracker * boardToCamera.inverse() *
                               world.laparoscope.cameraToLapBody.inverse());
  }
  const CameraToLapBodyResult extrinsics =
      CalibrateCameraToLapBody(lapBodyToTracker, result.boardToCamera);
  const Rigid3 error = world.laparoscope.cameraToLapBody.inverse() * extrinsics.cameraToLapBody;
  std::printf("CameraToLapBody error %.3f mm %.3f deg\n", error.translation().norm(),
              DegFromRad(RotationAngle(error)));
  EXPECT_LT(error.translation().norm(), 1.5);
  EXPECT_LT(DegFromRad(RotationAngle(error)), 0.3);
}

TEST_F(CameraCalibrationTest, TooFewViewsAreRefused) {
  const auto views = Detect({BoardView(0), BoardView(1), BoardView(2)});
  try {
    CalibrateIntrinsics(views, board_, truth_->width_px(), truth_->height_px());
    FAIL() << "three views were accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("at least 5"), std::string::npos) << error.what();
  }
}

TEST_F(CameraCalibrationTest, ParallelViewsAreRefused) {
  std::vector<Rigid3> poses;
  for (int k = 0; k < 6; ++k) {
    Rigid3 pose = Rigid3::Identity();
    pose.linear() = Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(-40.0 + 3.0 * k, -25.0 + 2.0 * k, 180.0 + 10.0 * k);
    poses.push_back(pose);
  }
  const auto views = Detect(poses);
  ASSERT_EQ(views.size(), poses.size());
  try {
    CalibrateIntrinsics(views, board_, truth_->width_px(), truth_->height_px());
    FAIL() << "views of one board tilt were accepted";
  } catch (const InputError& error) {
    std::printf("refused: %s\n", error.what());
    EXPECT_NE(std::string(error.what()).find("camera calibration"), std::string::npos);
  }
}

TEST_F(CameraCalibrationTest, BoardNotFoundInAnEmptyView) {
  Rigid3 away = BoardView(0);
  away.translation().x() += 900.0;
  EXPECT_FALSE(FindBoard(renderer_->Render(board_, away), board_));
}

// The telescope model reproduces the simulator's turned camera (World/Laparoscope.h).
TEST(TelescopeRotationTest, MatchesTheSimulatorsTurnedCamera) {
  const world::LaparoscopeGeometry lap = world::DefaultWorldConfig().laparoscope;
  const TelescopeCalibration calibration{lap.cameraToLapBody, lap.telescopeToLapBody};
  for (double angle : {-1.2, -0.3, 0.0, 0.45, 1.5}) {
    const Rigid3 telescope = world::TelescopeToLapBody(lap, angle);
    EXPECT_NEAR(TelescopeAngle_rad(calibration, telescope), angle, 1e-12);
    const Rigid3 expected = world::CameraToLapBody(lap, angle);
    EXPECT_LT((CameraToLapBodyAt(calibration, telescope).matrix() - expected.matrix()).norm(),
              1e-9);
  }
}

}  // namespace
}  // namespace emtrust
