#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/CalibrationSummary.h"

namespace emtrust {
namespace {

using ::testing::HasSubstr;

const CalibrationItem& Find(const std::vector<CalibrationItem>& items, const std::string& name) {
  for (const CalibrationItem& item : items) {
    if (item.name == name) return item;
  }
  static const CalibrationItem none{"(absent)", "", false};
  ADD_FAILURE() << "no item " << name;
  return none;
}

TEST(CalibrationSummaryTest, AnEmptyFileIsNotCalibratedButForTheDefaults) {
  const std::vector<CalibrationItem> items = SummarizeCalibration(PlusConfiguration());
  for (const char* name : {"X = ShaftToShaftBody", "Y = EmTrackerToEmBody", "Distrust threshold",
                           "Tip axis b", "Tip axis d", "ImageToTip", "Camera intrinsics",
                           "Camera distortion", "CameraToLapBody", "Time offsets"}) {
    EXPECT_FALSE(Find(items, name).calibrated) << name;
    EXPECT_EQ(Find(items, name).value, kNotCalibrated) << name;
  }
  EXPECT_EQ(Find(items, "Rotation weight").value, "3 mm/°");
  EXPECT_EQ(Find(items, "Redundancy method").value, "Paper");
  EXPECT_EQ(Find(items, "Max pose gap").value, "0.1 s");
}

TEST(CalibrationSummaryTest, ShowsWhatTheFileHolds) {
  EMTrustCalibration calibration;
  Rigid3 x = Rigid3::Identity();
  x.linear() << 0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6;
  x.translation() << 12.0, -35.0, 240.0;
  calibration.shaftToShaftBody = x;
  calibration.shaftToShaftBodyError_mm = 1.6021;
  calibration.distrustThreshold = 5.2081;
  calibration.redundancyMethod = RedundancyMethod::kRigid;
  calibration.tipAxisBase_mm = Eigen::Vector3d(1.0, 2.5, -3.0);
  Eigen::Matrix4d imageToTip = Eigen::Matrix4d::Identity();
  imageToTip.col(0).head<3>() = Eigen::Vector3d(0.0, 0.0, 0.05);
  imageToTip.col(1).head<3>() = Eigen::Vector3d(0.1, 0.0, 0.0);
  imageToTip.col(2).head<3>() = Eigen::Vector3d(0.0, 1.0, 0.0);
  calibration.imageToTip = imageToTip;
  CameraIntrinsics camera;
  camera.width_px = 720;
  camera.height_px = 576;
  camera.focalLength_px = Eigen::Vector2d(620.0, 621.5);
  camera.principalPoint_px = Eigen::Vector2d(360.0, 288.0);
  camera.distortion = {-0.32, 0.12, 0.0, 0.0, 0.0};
  calibration.camera = camera;
  PlusConfiguration configuration;
  WriteCalibration(calibration, &configuration);
  configuration.SetDeviceTimeOffset_s("OpticalTrackerDevice", -0.004);
  const std::vector<CalibrationItem> items = SummarizeCalibration(configuration);

  EXPECT_EQ(Find(items, "X = ShaftToShaftBody").value,
            " 0.3600  0.4800 -0.8000    12.00\n"
            "-0.8000  0.6000  0.0000   -35.00\n"
            " 0.4800  0.6400  0.6000   240.00\n"
            " 0.0000  0.0000  0.0000     1.00\n"
            "error 1.602 mm");
  EXPECT_FALSE(Find(items, "Y = EmTrackerToEmBody").calibrated);
  EXPECT_EQ(Find(items, "Distrust threshold").value, "5.208");
  EXPECT_EQ(Find(items, "Redundancy method").value, "Rigid");
  EXPECT_EQ(Find(items, "Tip axis b").value, "1.000, 2.500, -3.000 mm");
  EXPECT_THAT(Find(items, "ImageToTip").value, HasSubstr("\npixel size 0.0500 × 0.1000 mm"));
  EXPECT_EQ(Find(items, "Camera intrinsics").value,
            "720 × 576 px\nfocal length 620.0, 621.5 px\nprincipal point 360.0, 288.0 px");
  EXPECT_EQ(Find(items, "Camera distortion").value,
            "k1 -0.3200, k2 0.1200, k3 0.0000\np1 0.0000, p2 0.0000");
  EXPECT_EQ(Find(items, "Time offset OpticalTrackerDevice").value, "-0.0040 s");
}

TEST(CalibrationSummaryTest, AnInvalidCalibrationIsAnErrorNamingTheFile) {
  const PlusConfiguration configuration = PlusConfiguration::Parse(
      "<PlusConfiguration><EMTrust RedundancyMethod=\"Sideways\"/></PlusConfiguration>",
      "broken.xml");
  try {
    SummarizeCalibration(configuration);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("broken.xml"));
  }
}

}  // namespace
}  // namespace emtrust
