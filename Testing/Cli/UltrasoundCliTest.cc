// Runs `emtrust calibrate ultrasound` as a user would: on a rendered single-wall recording with
// known truth, on bad input, and on PLUS's N-wire recording (no wall: refused).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "CommandRun.h"
#include "Core/Calibration/SingleWallObservation.h"
#include "IO/Config/PlusConfiguration.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PlusData.h"
#include "Support/SyntheticUltrasoundRecording.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::JsonNumber;
using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("us", name); }

// 40 membrane views held for 5 frames each with the paper's EM noise, then the bead check.
TEST(UltrasoundCli, CalibratesARenderedRecordingAndBeatsThePapersCheck) {
  testing::Random random(11);
  testing::SingleWallSetup setup = testing::SingleWallSetup::Make(random);
  setup.imageSize_px = Eigen::Vector2d(400, 300);
  setup.truth.spacing_mm *= 1.6;  // the same field of view in fewer pixels: a smaller file
  const fs::path recording = TempPath("wall.igs.mha"), calibration = TempPath("calib.xml");
  WriteSequence(recording.string(),
                testing::MakeUltrasoundCalibrationRecording(setup, random, 40, 5, kPaperEmNoise));
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate ultrasound " + recording.string() +
                                         " --calibration " + calibration.string() + " --json",
                                     &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  const std::string json = out.substr(out.rfind("{\"ImageToProbe\""));
  std::printf("%s\n", out.c_str());
  EXPECT_EQ(JsonNumber(json, "WallFrames"), 200) << json;
  EXPECT_EQ(JsonNumber(json, "CheckTargets"), 20) << json;
  EXPECT_LT(JsonNumber(json, "CheckRms_mm"), 1.69) << json;
  EXPECT_NEAR(JsonNumber(json, "PixelSpacingX_mm"), setup.truth.spacing_mm.x(), 0.01) << json;
  EXPECT_NEAR(JsonNumber(json, "PixelSpacingY_mm"), setup.truth.spacing_mm.y(), 0.01) << json;

  const auto stored =
      PlusConfiguration::Load(calibration.string()).FindCoordinateDefinition("Image", "Tip");
  ASSERT_TRUE(stored);
  const ScaledImagePose image = ScaledImagePose::FromMatrix(stored->matrix, "test");
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), setup.imageSize_px}) {
    EXPECT_LT((image.PixelToTip(corner) - setup.truth.PixelToTip(corner)).norm(), 3.0);
  }
  fs::remove(recording);
  fs::remove(calibration);
}

// The whole chain on the built-in simulator: `emtrust simulate --scenario ultrasound-calibration`
// (B-scans halved in each direction against the default configuration, to keep the file small),
// then `calibrate ultrasound` on its B-scans, against the true calibration simulate writes.
TEST(UltrasoundCli, CalibratesTheSimulatorsUltrasoundCalibrationScenario) {
  std::ifstream in(EMTRUST_SIMULATOR_CONFIG);
  std::string config((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string full = "Width=\"820\" Height=\"616\" PixelSpacingMm=\"0.05 0.1\"";
  ASSERT_NE(config.find(full), std::string::npos);
  config.replace(config.find(full), full.size(),
                 "Width=\"410\" Height=\"308\" PixelSpacingMm=\"0.1 0.2\"");
  const fs::path configPath = TempPath("simulator.xml"), recording = TempPath("scan.igs.mha");
  const fs::path bscans = TempPath("scan_Ultrasound.igs.mha");
  const fs::path truth = TempPath("truth.xml"), calibration = TempPath("scan.xml");
  std::ofstream(configPath) << config;
  int exitCode = 0;
  std::string out =
      RunEmtrust("simulate --scenario ultrasound-calibration --config " + configPath.string() +
                     " --output " + recording.string() + " --truth-calibration " + truth.string(),
                 &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  out = RunEmtrust("calibrate ultrasound " + bscans.string() + " --calibration " +
                       calibration.string() + " --json",
                   &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  std::printf("%s\n", out.c_str());
  const std::string json = out.substr(out.rfind("{\"ImageToProbe\""));
  EXPECT_EQ(JsonNumber(json, "CheckTargets"), 20) << json;
  EXPECT_LT(JsonNumber(json, "CheckRms_mm"), 1.69) << json;
  const auto Image = [](const fs::path& file) {
    const auto definition =
        PlusConfiguration::Load(file.string()).FindCoordinateDefinition("Image", "Tip");
    return ScaledImagePose::FromMatrix(definition.value().matrix, file.string());
  };
  const ScaledImagePose found = Image(calibration), expected = Image(truth);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(410, 0),
                                        Eigen::Vector2d(0, 308), Eigen::Vector2d(410, 308)}) {
    EXPECT_LT((found.PixelToTip(corner) - expected.PixelToTip(corner)).norm(),
              4.0 * JsonNumber(json, "CornerUncertainty_mm"));
  }
  for (const fs::path& file :
       {configPath, recording, bscans, truth, calibration, TempPath("scan_Laparoscope.igs.mha")}) {
    fs::remove(file);
  }
}

TEST(UltrasoundCli, RefusesTooFewViewsWithOneLine) {
  testing::Random random(12);
  testing::SingleWallSetup setup = testing::SingleWallSetup::Make(random);
  setup.imageSize_px = Eigen::Vector2d(200, 150);
  setup.truth.spacing_mm *= 3.0;
  const fs::path recording = TempPath("few.igs.mha");
  WriteSequence(recording.string(),
                testing::MakeUltrasoundCalibrationRecording(setup, random, 30, 1, kPaperEmNoise));
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate ultrasound " + recording.string() + " --calibration " + TempPath("x.xml").string(),
      &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_NE(out.find("expected at least 40 B-scans with a detected wall line, got "),
            std::string::npos)
      << out;
  fs::remove(recording);
}

// PLUS's N-wire calibration recording shows wires, not a wall: the command must say so, not
// calibrate on what it wrongly takes for lines.
TEST(UltrasoundCli, RefusesPlusNWireRecording) {
  EMTRUST_REQUIRE_PLUS_DATA(nwires, "fCal_Test_Calibration_3NWires.igs.mha");
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate ultrasound " + nwires +
                                         " --probe-transform ProbeToReference --calibration " +
                                         TempPath("nwire.xml").string(),
                                     &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_NE(out.find("single-wall calibration"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(TempPath("nwire.xml")));
}

// PLUS's water-tank video with its separate tracker buffer: real B-scans of a real tank bottom
// with real poses, but the probe only translated up and down, which cannot determine the
// calibration; every frame's line is found and the command says why it refuses.
TEST(UltrasoundCli, RefusesPlusWaterTankTranslationAsDegenerate) {
  EMTRUST_REQUIRE_PLUS_DATA(video, "WaterTankBottomTranslationVideoBuffer.igs.mha");
  EMTRUST_REQUIRE_PLUS_DATA(tracker, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate ultrasound " + video + " --poses " + tracker +
                                         " --probe-transform ProbeToReference --calibration " +
                                         TempPath("tank.xml").string(),
                                     &exitCode);
  EXPECT_EQ(exitCode, 1) << out;
  EXPECT_NE(out.find("probe orientations: expected a spread of at least 10"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(TempPath("tank.xml")));
}

}  // namespace
}  // namespace emtrust
