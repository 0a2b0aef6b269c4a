// Runs `emtrust calibrate temporal` as a user would, on PLUS's water-tank tracker buffer
// (skipped when the data is absent).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "IO/Config/PlusConfiguration.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

// Standard output of a command line (standard error discarded); `exitCode` its status.
std::string RunEmtrust(const std::string& arguments, int* exitCode) {
  FILE* pipe = popen((std::string(EMTRUST_EXECUTABLE) + " " + arguments + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// The number after "key": in a one-line JSON object.
double JsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 3));
}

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
