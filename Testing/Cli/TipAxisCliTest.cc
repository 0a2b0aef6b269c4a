// Runs `emtrust calibrate tipaxis` as a user would: on the simulator's tip-axis calibration
// session against the true axis the simulator writes, and on recordings it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "CommandRun.h"
#include "Core/Geometry/RigidTransform.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/PlusConfiguration.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("tipaxis", name); }

EMTrustCalibration CalibrationIn(const fs::path& file) {
  return ReadCalibration(PlusConfiguration::Load(file.string()));
}

// Lines of the output that report an error ("emtrust: …"); progress lines ("emtrust
// calibrate: …") do not count.
int ErrorLines(const std::string& output) {
  std::istringstream lines(output);
  int errors = 0;
  for (std::string line; std::getline(lines, line);) errors += line.rfind("emtrust: ", 0) == 0;
  return errors;
}

TEST(TipAxisCli, CalibratesTheSimulatorsTipAxisScenario) {
  const fs::path recording = TempPath("turns.igs.mha"), truth = TempPath("truth.xml");
  const fs::path calibration = TempPath("calib.xml");
  int exitCode = 0;
  std::string out = RunEmtrust("simulate --scenario tipaxis-calibration --seed 3 --output " +
                                   recording.string() + " --truth-calibration " + truth.string(),
                               &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  out = RunEmtrust(
      "calibrate tipaxis " + recording.string() + " --calibration " + calibration.string(),
      &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  std::printf("%s", out.c_str());
  const EMTrustCalibration expected = CalibrationIn(truth), found = CalibrationIn(calibration);
  ASSERT_TRUE(expected.tipAxisBase_mm && expected.tipAxisDirection);
  ASSERT_TRUE(found.tipAxisBase_mm && found.tipAxisDirection);
  // Both b are the axis point nearest the Tip origin, so they are compared as points.
  const Eigen::Vector3d d = expected.tipAxisDirection->normalized();
  const Eigen::Vector3d offset_mm = *found.tipAxisBase_mm - *expected.tipAxisBase_mm;
  EXPECT_LT(offset_mm.norm(), 1.0) << offset_mm.transpose();
  const double angle_deg = DegFromRad(std::acos(std::min(1.0, d.dot(*found.tipAxisDirection))));
  EXPECT_LT(angle_deg, 1.0);
  std::printf("b off by %.2f mm, d by %.2f deg\n", offset_mm.norm(), angle_deg);
  for (const fs::path& file : {recording, truth, calibration}) fs::remove(file);
}

// A recording without the cylinder sensor: refused in one line, and no calibration written.
TEST(TipAxisCli, RefusesARecordingWithoutTheCylinderInOneLine) {
  const fs::path recording = TempPath("freehand.igs.mha"), calibration = TempPath("none.xml");
  int exitCode = 0;
  std::string out = RunEmtrust(
      "simulate --scenario freehand --duration 2 --no-images --output " + recording.string(),
      &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  out = RunEmtrust(
      "calibrate tipaxis " + recording.string() + " --calibration " + calibration.string(),
      &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_EQ(ErrorLines(out), 1) << out;
  EXPECT_NE(out.find("CylinderToEmTracker"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(calibration));
  fs::remove(recording);
}

TEST(TipAxisCli, RefusesAFileThatIsNoRecordingInOneLine) {
  const fs::path notARecording = TempPath("text.igs.mha");
  std::ofstream(notARecording) << "not a sequence file\n";
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate tipaxis " + notARecording.string() +
                                         " --calibration " + TempPath("none.xml").string(),
                                     &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_EQ(ErrorLines(out), 1) << out;
  fs::remove(notARecording);
}

}  // namespace
}  // namespace emtrust
