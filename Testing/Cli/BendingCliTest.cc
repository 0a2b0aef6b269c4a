// Runs `emtrust calibrate bending` as a user would: on the simulator's bending sweep against the
// simulated tip's true section, and on recordings it must refuse.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "CommandRun.h"
#include "IO/Config/CalibrationFile.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::JsonNumber;
using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("bending", name); }

std::string Simulate(const std::string& scenario, const fs::path& recording,
                     const fs::path& truth) {
  int exitCode = 0;
  const std::string out =
      RunEmtrust("simulate --scenario " + scenario + " --seed 2 --no-images --output " +
                     recording.string() + " --truth-calibration " + truth.string(),
                 &exitCode);
  EXPECT_EQ(exitCode, 0) << out;
  return out;
}

// The simulated tip: a 30 mm constant-curvature section (WorldConfig), sensors 5.85 mm off its
// axis 10 mm before and 8 mm after it; EM noise 1.4 mm, 0.5° per sensor.
TEST(BendingCli, CalibratesTheSimulatorsBendingSweep) {
  const fs::path recording = TempPath("sweep.igs.mha"), calibration = TempPath("calib.xml");
  Simulate("bending-calibration", recording, calibration);
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate bending " + recording.string() + " --calibration " +
                                         calibration.string() + " --json",
                                     &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  std::printf("%s", out.c_str());
  const EMTrustCalibration found = ReadCalibration(PlusConfiguration::Load(calibration.string()));
  ASSERT_TRUE(found.bending);
  EXPECT_NEAR(found.bending->model.length_mm, 30.0, 1.5);
  // The base sits 10 mm ahead of the shaft sensor and 5.85 mm to its side (within the weakly
  // determined straight pose's reach, the section's 30 mm times a few degrees).
  EXPECT_NEAR(found.bending->model.bendBaseToShaft.translation().norm(), std::hypot(10.0, 5.85),
              2.0);
  // The noise of both sensors on their relative pose (1.98 mm), less what the bending takes up.
  EXPECT_LT(JsonNumber(out, "ResidualRms_mm"), 1.98 * 1.1);
  EXPECT_GT(JsonNumber(out, "ResidualRms_mm"), 0.5);
  EXPECT_LT(JsonNumber(out, "MinA_deg"), -60.0);
  EXPECT_GT(JsonNumber(out, "MaxB_deg"), 60.0);
  EXPECT_TRUE(found.shaftToShaftBody) << "the rest of the calibration kept";
  fs::remove(recording);
  fs::remove(calibration);
}

// The tip distrust's threshold needs 1 / rate clean samples: a sweep too short for the rate asked
// keeps its bending model, without a threshold, and says why.
TEST(BendingCli, ASweepTooShortForTheFalseAlarmRateKeepsTheModelWithoutAThreshold) {
  const fs::path recording = TempPath("short.igs.mha"), calibration = TempPath("calib3.xml");
  Simulate("bending-calibration", recording, calibration);
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate bending " + recording.string() + " --calibration " +
                                         calibration.string() + " --false-alarm-rate 0.0001",
                                     &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  EXPECT_NE(out.find("no tip distrust threshold"), std::string::npos) << out;
  EXPECT_NE(out.find("at least 10000 samples"), std::string::npos) << out;
  const EMTrustCalibration found = ReadCalibration(PlusConfiguration::Load(calibration.string()));
  ASSERT_TRUE(found.bending);
  EXPECT_FALSE(found.bending->tipDistrustThreshold_mm);
  EXPECT_EQ(MakeTipEstimatorSettings(found)->source, DistrustSource::kShaft);
  fs::remove(recording);
  fs::remove(calibration);
}

TEST(BendingCli, AStraightTipIsRefusedForItsRange) {
  const fs::path recording = TempPath("straight.igs.mha"), calibration = TempPath("calib2.xml");
  Simulate("handeye-calibration", recording, calibration);
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate bending " + recording.string() + " --calibration " + calibration.string(),
      &exitCode);
  EXPECT_NE(exitCode, 0);
  EXPECT_NE(out.find("each way in both parameters"), std::string::npos) << out;
  EXPECT_FALSE(ReadCalibration(PlusConfiguration::Load(calibration.string())).bending)
      << "nothing written";
  fs::remove(recording);
  fs::remove(calibration);
}

}  // namespace
}  // namespace emtrust
