// Runs `emtrust calibrate tipbody` as a user would: on the simulator's hand-eye session, whose
// tip body is tracked, against the true TipToTipBody, and on recordings it must refuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "CommandRun.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PoseMatchers.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::JsonNumber;
using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("tipbody", name); }

EMTrustCalibration CalibrationIn(const fs::path& file) {
  return ReadCalibration(PlusConfiguration::Load(file.string()));
}

class TipBodyCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    int exitCode = 0;
    const std::string out =
        RunEmtrust("simulate --scenario handeye-calibration --seed 5 --no-images --output " +
                       Recording().string() + " --truth-calibration " + Truth().string(),
                   &exitCode);
    ASSERT_EQ(exitCode, 0) << out;
  }
  static void TearDownTestSuite() {
    for (const fs::path& file : {Recording(), Truth()}) fs::remove(file);
  }
  static fs::path Recording() { return TempPath("handeye.igs.mha"); }
  static fs::path Truth() { return TempPath("truth.xml"); }

  // The true calibration without TipToTipBody, as a user has it before this command.
  static fs::path CalibrationWithoutTipBody(const std::string& name) {
    EMTrustCalibration calibration = CalibrationIn(Truth());
    calibration.tipToTipBody.reset();
    calibration.tipToTipBodyError_mm.reset();
    PlusConfiguration configuration;
    WriteCalibration(calibration, &configuration);
    const fs::path path = TempPath(name);
    configuration.Save(path.string());
    return path;
  }
};

TEST_F(TipBodyCli, RecoversTheSimulatorsTipToTipBody) {
  const fs::path calibration = CalibrationWithoutTipBody("calib.xml");
  ASSERT_FALSE(CalibrationIn(calibration).tipToTipBody);
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate tipbody " + Recording().string() +
                                         " --calibration " + calibration.string() + " --json",
                                     &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  const EMTrustCalibration found = CalibrationIn(calibration);
  const EMTrustCalibration truth = CalibrationIn(Truth());
  ASSERT_TRUE(found.tipToTipBody && truth.tipToTipBody && found.tipToTipBodyError_mm);
  // The loop's noise (0.4 mm per optical body, 1.4 mm EM: 1.5 mm per frame) averages over the
  // ~20 frames of each station to 0.34 mm, and X is fitted to 24 such stations whose rotations
  // span up to 60°: its error is a small multiple of 0.34 / √24 ≈ 0.07 mm; 0.5 mm and 0.25°
  // leave that multiple room up to 7.
  EXPECT_TRUE(testing::PosesNear(*found.tipToTipBody, *truth.tipToTipBody, 0.5, RadFromDeg(0.25)));
  // The loop's noise (0.4 mm per optical body, 1.4 mm EM) gives a residual near 1.5 mm.
  EXPECT_GT(*found.tipToTipBodyError_mm, 0.5);
  EXPECT_LT(*found.tipToTipBodyError_mm, 4.5);
  EXPECT_LT(JsonNumber(out, "EmTrackerToEmBodyDifference_mm"), 3.0) << out;
  EXPECT_LT(JsonNumber(out, "EmTrackerToEmBodyDifference_deg"), 1.0) << out;
  // 24 stations of 0.5 s at 40 Hz, every frame one station, less the few with a hidden body.
  EXPECT_GT(JsonNumber(out, "Stations"), 24.0 * 20.0 * 0.95) << out;
  // Everything else in the file is kept.
  EXPECT_TRUE(testing::PosesNear(*found.shaftToShaftBody, *truth.shaftToShaftBody, 1e-9, 1e-9));
  fs::remove(calibration);
}

TEST_F(TipBodyCli, RecordingWithoutTheTipBodyIsRefusedWithWhatItHolds) {
  Sequence recording = ReadSequence(Recording().string());
  Sequence stripped(recording.geometry());
  for (SequenceFrame frame : recording.frames()) {
    auto& transforms = frame.transforms;
    transforms.erase(
        std::remove_if(transforms.begin(), transforms.end(),
                       [](const SequenceTransform& t) { return t.name == "TipBodyToTracker"; }),
        transforms.end());
    stripped.AddFrame(frame);
  }
  const fs::path path = TempPath("stripped.igs.mha");
  WriteSequence(path.string(), stripped);
  const fs::path calibration = CalibrationWithoutTipBody("calib_stripped.xml");
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate tipbody " + path.string() + " --calibration " + calibration.string(), &exitCode);
  EXPECT_NE(exitCode, 0);
  EXPECT_NE(out.find("expected frames with TipBodyToTracker"), std::string::npos) << out;
  EXPECT_NE(out.find("ShaftBodyToTracker"), std::string::npos) << "lists what it holds: " << out;
  EXPECT_FALSE(CalibrationIn(calibration).tipToTipBody) << "nothing written";
  fs::remove(path);
  fs::remove(calibration);
}

TEST_F(TipBodyCli, DistortedRecordingIsRefusedForItsResidual) {
  const fs::path path = TempPath("protocol.igs.mha");
  int exitCode = 0;
  std::string out = RunEmtrust(
      "simulate --scenario paper-protocol --seed 2 --no-images --output " + path.string(),
      &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  const fs::path calibration = CalibrationWithoutTipBody("calib_distorted.xml");
  out = RunEmtrust("calibrate tipbody " + path.string() + " --calibration " + calibration.string(),
                   &exitCode);
  EXPECT_NE(exitCode, 0);
  EXPECT_NE(out.find("clean field"), std::string::npos) << out;
  EXPECT_FALSE(CalibrationIn(calibration).tipToTipBody) << "nothing written";
  fs::remove(path);
  fs::remove(calibration);
}

TEST_F(TipBodyCli, TooFewStationsIsRefusedWithAReason) {
  const Sequence all = ReadSequence(Recording().string());
  Sequence two(all.geometry());
  two.AddFrame(all.frame(0));
  two.AddFrame(all.frame(1));
  const fs::path path = TempPath("two.igs.mha");
  WriteSequence(path.string(), two);
  const fs::path calibration = CalibrationWithoutTipBody("calib_two.xml");
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate tipbody " + path.string() + " --calibration " + calibration.string(), &exitCode);
  EXPECT_NE(exitCode, 0);
  EXPECT_NE(out.find("station"), std::string::npos) << out;
  fs::remove(path);
  fs::remove(calibration);
}

}  // namespace
}  // namespace emtrust
