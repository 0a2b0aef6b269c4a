// Runs `emtrust calibrate camera` as a user would: on a folder of rendered chessboard views
// (BoardRenderer, the default laparoscope's lens) with poses.csv from a known CameraToLapBody,
// and on too few views.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "BoardRenderer.h"
#include "CommandRun.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/PlusConfiguration.h"
#include "IO/Sequence/SequenceWriter.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("camera", name); }

Rigid3 MakePose(double angle_rad, const Eigen::Vector3d& axis, const Eigen::Vector3d& t_mm) {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  pose.translation() = t_mm;
  return pose;
}

// The camera's true place on the laparoscope body and the board's in the Tracker frame.
const Rigid3 kCameraToLapBody = MakePose(0.4, {0.2, 1.0, -0.3}, {12.0, -30.0, 250.0});
const Rigid3 kBoardToTracker = MakePose(0.8, {1.0, 2.0, 0.5}, {100.0, -50.0, -1300.0});

Eigen::Matrix4d LapBodyToTracker(const Rigid3& boardToCamera) {
  return (kBoardToTracker * boardToCamera.inverse() * kCameraToLapBody.inverse()).matrix();
}

// FOLDER/view<k>.png and FOLDER/poses.csv for the first `views` of testing::BoardView.
fs::path WriteBoardFolder(const std::string& name, int views) {
  const fs::path folder = TempPath(name);
  fs::create_directories(folder);
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const testing::BoardRenderer renderer(camera);
  std::ofstream poses(folder / "poses.csv");
  poses << "Image";
  for (int k = 0; k < 16; ++k) poses << ",LapBodyToTracker_m" << k / 4 << k % 4;
  poses << "\n";
  for (int k = 0; k < views; ++k) {
    const Rigid3 boardToCamera = testing::BoardView(k);
    const std::string image = "view" + std::to_string(k) + ".png";
    cv::imwrite((folder / image).string(), renderer.Render(CalibrationBoard{}, boardToCamera));
    const Eigen::Matrix4d lapBodyToTracker = LapBodyToTracker(boardToCamera);
    poses << image;
    char cell[32];
    for (int i = 0; i < 16; ++i) {
      std::snprintf(cell, sizeof cell, ",%.17g", lapBodyToTracker(i / 4, i % 4));
      poses << cell;
    }
    poses << "\n";
  }
  return folder;
}

// A laparoscope recording as `emtrust simulate` writes one (RGB frames, LapBodyToTracker per
// frame), each view held for two frames, with a frame between views whose pose is invalid.
fs::path WriteBoardRecording(const std::string& name) {
  const CameraModel camera = CameraModel::DefaultLaparoscope();
  const testing::BoardRenderer renderer(camera);
  ImageGeometry geometry;
  geometry.width = std::size_t(camera.width_px());
  geometry.height = std::size_t(camera.height_px());
  geometry.components = 3;
  Sequence recording(geometry);
  for (int k = 0; k < 10; ++k) {
    const Rigid3 boardToCamera = testing::BoardView(k);
    cv::Mat rgb;
    cv::cvtColor(renderer.Render(CalibrationBoard{}, boardToCamera), rgb, cv::COLOR_GRAY2RGB);
    for (int copy = 0; copy < 3; ++copy) {
      SequenceFrame frame;
      frame.timestamp_s = 0.04 * double(recording.frameCount());
      frame.imageStatus = ImageStatus::kOk;
      frame.transforms.push_back(
          SequenceTransform{"LapBodyToTracker", LapBodyToTracker(boardToCamera),
                            copy == 2 ? TransformStatus::kInvalid : TransformStatus::kOk});
      recording.AddFrame(frame, rgb.data);
    }
  }
  const fs::path path = TempPath(name);
  WriteSequence(path.string(), recording);
  return path;
}

void ExpectTheTruth(const fs::path& calibration) {
  const EMTrustCalibration found = ReadCalibration(PlusConfiguration::Load(calibration.string()));
  ASSERT_TRUE(found.camera && found.cameraToLapBody);
  const CameraModel truth = CameraModel::DefaultLaparoscope();
  EXPECT_EQ(found.camera->width_px, truth.width_px());
  EXPECT_EQ(found.camera->height_px, truth.height_px());
  EXPECT_NEAR(found.camera->focalLength_px.x(), truth.fx_px(), 1.5);
  EXPECT_NEAR(found.camera->focalLength_px.y(), truth.fy_px(), 1.5);
  EXPECT_NEAR(found.camera->principalPoint_px.x(), truth.cx_px(), 1.5);
  EXPECT_NEAR(found.camera->principalPoint_px.y(), truth.cy_px(), 1.5);
  EXPECT_NEAR(found.camera->distortion[0], truth.distortion().k1, 0.01);
  EXPECT_NEAR(found.camera->distortion[1], truth.distortion().k2, 0.02);
  const Rigid3 error = kCameraToLapBody.inverse() * *found.cameraToLapBody;
  EXPECT_LT(error.translation().norm(), 1.5);
  EXPECT_LT(DegFromRad(RotationAngle(error)), 0.3);
}

TEST(CameraCli, CalibratesRenderedChessboardViews) {
  const fs::path folder = WriteBoardFolder("views", 10), calibration = TempPath("calib.xml");
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate camera " + folder.string() + " --calibration " + calibration.string(), &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  std::printf("%s", out.c_str());
  ExpectTheTruth(calibration);
  fs::remove_all(folder);
  fs::remove(calibration);
}

// Every second frame: each view once, frames with an invalid pose skipped.
TEST(CameraCli, CalibratesARecordingOfRgbFrames) {
  const fs::path recording = WriteBoardRecording("board.igs.mha");
  const fs::path calibration = TempPath("recorded.xml");
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate camera " + recording.string() + " --every 2" +
                                         " --calibration " + calibration.string() + " --json",
                                     &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  std::printf("%s", out.c_str());
  EXPECT_EQ(testing::JsonNumber(out.substr(out.rfind('{')), "Views"), 10) << out;
  ExpectTheTruth(calibration);
  fs::remove(recording);
  fs::remove(calibration);
}

TEST(CameraCli, RefusesTooFewViewsWithTheReason) {
  const fs::path folder = WriteBoardFolder("few", 3), calibration = TempPath("few.xml");
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate camera " + folder.string() + " --calibration " + calibration.string(), &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_NE(out.find("at least 5"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(calibration));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace emtrust
