// EMTrustHost as a user starts it, under Xvfb with Mesa's software OpenGL: the whole window's
// screenshot checked by its pixels (the indicator and the video's outline in the state's colour,
// a textured 3D scene, a plot with data and threshold), fed by the in-process simulator and by a
// running `emtrust devices`; its downstream server read by OpenIGTLink's own example client; and
// its refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ChildProcess.h"
#include "Host/SimulatorCalibration.h"
#include "Vision/BScanOverlay.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using Process = testing::ChildProcess;
constexpr std::chrono::milliseconds kWait{90000};

class HostApp : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) /
              ("emtrust_host_app_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(folder_);
  }
  fs::path File(const std::string& name) const { return folder_ / name; }
  fs::path folder_;
};

struct Rect {
  int x, y, width, height;
};

Rect RectOf(const nlohmann::json& layout, const char* widget) {
  const auto& r = layout.at("Widgets").at(widget);
  return {r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>()};
}

// Pixels of `image` inside `rect` within `tolerance` of the colour (RGB).
int CountNear(const cv::Mat& image, const Rect& rect, const OutlineStyle& colour,
              int tolerance = 12) {
  int count = 0;
  for (int y = rect.y; y < rect.y + rect.height && y < image.rows; ++y) {
    for (int x = rect.x; x < rect.x + rect.width && x < image.cols; ++x) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      count += std::abs(bgr[2] - colour.red) <= tolerance &&
               std::abs(bgr[1] - colour.green) <= tolerance &&
               std::abs(bgr[0] - colour.blue) <= tolerance;
    }
  }
  return count;
}

// Distinct grey levels (R = G = B) inside `rect`: a textured B-scan has many, flat shading few.
int GreyLevels(const cv::Mat& image, const Rect& rect) {
  std::array<bool, 256> seen{};
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (p[0] == p[1] && p[1] == p[2]) seen[p[0]] = true;
    }
  }
  return static_cast<int>(std::count(seen.begin(), seen.end(), true));
}

TrustState StateNamed(const std::string& name) {
  for (TrustState s :
       {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected, TrustState::kUnknown}) {
    if (name == ToString(s)) return s;
  }
  ADD_FAILURE() << "no state " << name;
  return TrustState::kUnknown;
}

// The screenshot's checks that any run of the application must pass.
void CheckScreenshot(const fs::path& png) {
  const cv::Mat shot = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty()) << png;
  std::ifstream in(png.string() + ".json");
  const nlohmann::json layout = nlohmann::json::parse(in);
  SCOPED_TRACE(png.string() + ": " + layout.dump());
  const auto& window = layout.at("Window");
  EXPECT_EQ(shot.cols, window[2].get<int>()) << "the screenshot is the whole window";
  EXPECT_EQ(shot.rows, window[3].get<int>());
  const TrustState state = StateNamed(layout.at("State").get<std::string>());
  EXPECT_NE(state, TrustState::kUnknown) << "the simulator's state settled on a known one";
  const OutlineStyle colour = OutlineStyleOf(state);
  const Rect trust = RectOf(layout, "Trust");
  EXPECT_GT(CountNear(shot, trust, colour, 2), trust.width * trust.height / 2)
      << "the indicator is filled with the colour of " << ToString(state);
  const Rect video = RectOf(layout, "Video");
  EXPECT_GT(CountNear(shot, video, colour, 30), 200)
      << "the video shows the B-scan outlined in the indicator's colour";
  for (TrustState other : {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected}) {
    if (other == state) continue;
    EXPECT_LT(CountNear(shot, video, OutlineStyleOf(other), 30), CountNear(shot, video, colour, 30))
        << "the video's outline is mostly " << ToString(state) << ", not " << ToString(other);
  }
  const Rect scene = RectOf(layout, "Scene");
  EXPECT_GT(GreyLevels(shot, scene), 40) << "the 3D view shows the textured B-scan";
  EXPECT_GT(CountNear(shot, scene, colour, 30), 20) << "the B-scan's frame in the state's colour";
  const Rect plot = RectOf(layout, "Distrust");
  EXPECT_GT(CountNear(shot, plot, {200, 0, 160, false}, 10), plot.width / 4) << "threshold line";
  EXPECT_GT(CountNear(shot, plot, {0, 90, 200, false}, 10), 50) << "distrust line";
  EXPECT_GT(layout.at("EvaluatedSamples").get<int>(), 100);
}

TEST_F(HostApp, OnTheSimulatorItShowsStatePlotVideoAndSceneAlike) {
  const fs::path png = File("simulator.png");
  Process host(EMTRUST_HOST_EXECUTABLE,
               {"--simulator", "--scenario", "paper-protocol", "--seed", "2", "--screenshot",
                png.string(), "--quit-after", "20"},
               File("host.txt"), kWait);
  ASSERT_TRUE(host.started());
  ASSERT_EQ(host.Wait(), 0) << host.Errors();
  CheckScreenshot(png);
}

TEST_F(HostApp, OnARunningDeviceServerItShowsTheSame) {
  SimulatorCalibration(DefaultSimulatorConfig()).Save(File("truth.xml").string());
  Process devices({"devices", "--config", DefaultSimulatorConfig(), "--scenario", "paper-protocol",
                   "--seed", "2", "--port", "0"},
                  File("devices.txt"), kWait);
  // The device set's servers: tracking and B-scans on the first, the video on the second.
  const std::vector<std::uint16_t> ports = devices.Ports(2);
  ASSERT_EQ(ports.size(), 2u) << devices.Errors();
  const fs::path png = File("upstream.png");
  Process host(EMTRUST_HOST_EXECUTABLE,
               {"--upstream", "127.0.0.1:" + std::to_string(ports[0]), "--upstream",
                "127.0.0.1:" + std::to_string(ports[1]), "--calibration",
                File("truth.xml").string(), "--screenshot", png.string(), "--quit-after", "20"},
               File("host.txt"), kWait);
  ASSERT_EQ(host.Wait(), 0) << host.Errors();
  CheckScreenshot(png);
}

TEST_F(HostApp, ItsDownstreamServerFeedsOpenIGTLinksExampleClientAsRunDoes) {
#ifndef EMTRUST_RECEIVE_CLIENT
  GTEST_SKIP() << "OpenIGTLink's example ReceiveClient is not built: install Debian's "
                  "openigtlink-examples (scripts/install-deps.sh)";
#else
  Process host(EMTRUST_HOST_EXECUTABLE, {"--simulator", "--listen", "0", "--quit-after", "12"},
               File("host.txt"), kWait);
  const std::uint16_t port = host.Port();
  ASSERT_NE(port, 0) << host.Errors();
  Process client(EMTRUST_RECEIVE_CLIENT, {"127.0.0.1", std::to_string(port)}, File("client.txt"),
                 kWait);
  EXPECT_EQ(host.Wait(), 0) << host.Errors();
  client.Kill(SIGTERM);
  std::ifstream in(File("client.txt"));
  const std::string output((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(output.find("Receiving TRANSFORM data type."), std::string::npos)
      << output.substr(0, 500);
  EXPECT_NE(output.find("Device Name           : Overlay"), std::string::npos);
  EXPECT_NE(output.find("Device Name           : Ultrasound"), std::string::npos);
  EXPECT_NE(output.find("Receiving STRING data type."), std::string::npos);
  EXPECT_NE(output.find("\"State\": "), std::string::npos) << "the EMTrustStatus JSON";
#endif
}

TEST_F(HostApp, WithoutADisplayItSaysSoInOneLineAndFails) {
  Process host("/usr/bin/env",
               {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", "-u", "QT_QPA_PLATFORM",
                EMTRUST_HOST_EXECUTABLE, "--simulator"},
               File("host.txt"), kWait);
  EXPECT_NE(host.Wait(), 0);
  const std::string errors = host.Errors();
  EXPECT_NE(errors.find("no display"), std::string::npos) << errors;
  EXPECT_NE(errors.find("emtrust run"), std::string::npos) << errors;
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
}

TEST_F(HostApp, BadArgumentsFailWithOneLine) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"--upstream", "nohost"},
        {"--upstream", "127.0.0.1:1", "--simulator"},
        {"--calibration", "/nonexistent.xml"},
        {"--screenshot", "x.png"}}) {
    Process host(EMTRUST_HOST_EXECUTABLE, arguments, File("bad.txt"), kWait);
    EXPECT_NE(host.Wait(), 0) << arguments[0];
    const std::string errors = host.Errors();
    EXPECT_LE(std::count(errors.begin(), errors.end(), '\n'), 2) << errors;
  }
}

}  // namespace
}  // namespace emtrust
