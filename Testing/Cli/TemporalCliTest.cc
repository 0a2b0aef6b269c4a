// Runs `emtrust calibrate temporal` as a user would, on PLUS's water-tank tracker buffer
// (skipped when the data is absent).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "CommandRun.h"
#include "IO/Config/PlusConfiguration.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::JsonNumber;
using testing::RunEmtrust;

TEST(TemporalCliTest, TrackerBufferAgainstItselfPrintsZeroLagAndStoresTheOffset) {
  EMTRUST_REQUIRE_PLUS_DATA(buffer, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  const fs::path calibration =
      fs::path(::testing::TempDir()) / ("temporal_" + std::to_string(getpid()) + ".xml");
  fs::remove(calibration);
  int exitCode = 0;
  const std::string out = RunEmtrust(
      "calibrate temporal --fixed " + buffer + " --fixed-transform ProbeToReference --moving " +
          buffer + " --moving-transform ProbeToReference --moving-device Tracker " +
          "--calibration " + calibration.string() + " --json",
      &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  const std::string json = out.substr(out.rfind("{\"MovingLag_s\""));
  EXPECT_NEAR(JsonNumber(json, "MovingLag_s"), 0.0, 1e-4) << json;
  EXPECT_GT(JsonNumber(json, "Quality"), 0.999) << json;
  EXPECT_NE(json.find("\"Reliable\": true"), std::string::npos) << json;
  const auto offset = PlusConfiguration::Load(calibration.string()).DeviceTimeOffset_s("Tracker");
  ASSERT_TRUE(offset.has_value());
  EXPECT_NEAR(*offset, 0.0, 1e-4);
  fs::remove(calibration);
}

TEST(TemporalCliTest, UnknownTransformIsOneClearLine) {
  EMTRUST_REQUIRE_PLUS_DATA(buffer, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  int exitCode = 0;
  const std::string out = RunEmtrust("calibrate temporal --fixed " + buffer +
                                         " --fixed-transform NeedleToReference --moving " + buffer +
                                         " --moving-transform ProbeToReference",
                                     &exitCode);
  EXPECT_EQ(exitCode, 1);
  EXPECT_NE(out.find("NeedleToReference"), std::string::npos) << out;
  EXPECT_NE(out.find("ProbeToTracker"), std::string::npos) << out;  // lists what is stored
}

TEST(TemporalCliTest, WaterTankVideoAgainstTheTrackerBufferCorrelatesWell) {
  EMTRUST_REQUIRE_PLUS_DATA(video, "WaterTankBottomTranslationVideoBuffer.igs.mha");
  EMTRUST_REQUIRE_PLUS_DATA(buffer, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  int exitCode = 0;
  const std::string out =
      RunEmtrust("calibrate temporal --fixed " + video + " --fixed-video --moving " + buffer +
                     " --moving-transform ProbeToReference --json",
                 &exitCode);
  ASSERT_EQ(exitCode, 0) << out;
  const std::string json = out.substr(out.rfind("{\"MovingLag_s\""));
  std::printf("%s\n", json.c_str());
  EXPECT_GT(JsonNumber(json, "Quality"), 0.95) << json;
  EXPECT_NE(json.find("\"Reliable\": true"), std::string::npos) << json;
  EXPECT_LT(std::abs(JsonNumber(json, "MovingLag_s")), 0.3) << json;
}

}  // namespace
}  // namespace emtrust
