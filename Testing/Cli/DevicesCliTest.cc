// `emtrust devices` as a user runs it: the real binary on port 0, received over loopback by our
// IgtlClient while misbehaving clients come and go, stopped by SIGTERM; and its bad-input errors.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <thread>

#include "ChildProcess.h"
#include "DeviceTestData.h"
#include "IGTL/IgtlClient.h"
#include "IO/Sequence/SequenceWriter.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
constexpr milliseconds kWait{10000};

class DevicesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_devices_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    WriteSequence((folder_ / "small.igs.mha").string(), testing::SmallRecording(5));
  }
  void TearDown() override {
    process_.reset();
    fs::remove_all(folder_);
  }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

  // Starts `emtrust devices` with `arguments`, standard error into a file.
  void Start(const std::vector<std::string>& arguments) {
    std::vector<std::string> words = {"devices"};
    words.insert(words.end(), arguments.begin(), arguments.end());
    process_ = std::make_unique<testing::ChildProcess>(words, folder_ / "stderr.txt", kWait);
    ASSERT_TRUE(process_->started());
  }
  std::uint16_t WaitForPort() const { return process_->Port(); }
  // Starts the server with `arguments` and connects `client_` to it; false (with a failure)
  // when either does not come up within the bound.
  bool ServeAndConnect(const std::vector<std::string>& arguments) {
    Start(arguments);
    port_ = WaitForPort();
    EXPECT_NE(port_, 0) << Errors();
    if (port_ == 0) return false;
    IgtlClientOptions options;
    options.port = port_;
    client_ = std::make_unique<IgtlClient>(options);
    client_->Start();
    EXPECT_TRUE(client_->WaitConnected(kWait));
    return client_->stats().connected;
  }
  int WaitForExit() { return process_->Wait(); }
  bool Signal(int signal) const { return process_->Signal(signal); }
  std::string Errors() const { return process_->Errors(); }

  fs::path folder_;
  std::unique_ptr<testing::ChildProcess> process_;
  std::uint16_t port_ = 0;
  std::unique_ptr<IgtlClient> client_;
};

int RawConnect(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  return fd;
}

// Pops until every name in `wanted` has arrived or the bound passes.
std::set<std::string> Receive(IgtlClient& client, const std::set<std::string>& wanted) {
  std::set<std::string> seen;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (seen != wanted && std::chrono::steady_clock::now() < deadline) {
    if (auto message = client.Pop(milliseconds(100))) seen.insert(DeviceName(*message));
  }
  return seen;
}

TEST_F(DevicesCli, ServesAReplayToAGoodClientDespiteBadOnesAndStopsOnSigterm) {
  ASSERT_TRUE(ServeAndConnect({"--replay", File("small.igs.mha"), "--port", "0", "--repeat"}));
  IgtlClient& good = *client_;
  const std::uint16_t port = port_;
  const std::set<std::string> all = {"ProbeToTracker", "ReferenceToTracker", "StylusToTracker",
                                     "Image"};
  EXPECT_EQ(Receive(good, all), all);

  const int garbage = RawConnect(port);
  const std::string noise(200, 'x');
  EXPECT_EQ(::send(garbage, noise.data(), noise.size(), MSG_NOSIGNAL), 200);
  const int halfHeader = RawConnect(port);
  EXPECT_EQ(::send(halfHeader, "\x00\x01TRANSFORM", 11, MSG_NOSIGNAL), 11);
  ::close(halfHeader);  // gone mid-message
  const int neverReads = RawConnect(port);
  // Still receiving everything, now without one old message left in the queue.
  while (good.Pop()) {
  }
  EXPECT_EQ(Receive(good, all), all);
  EXPECT_EQ(good.stats().decodeErrors, 0u);

  ASSERT_TRUE(Signal(SIGTERM));
  EXPECT_EQ(WaitForExit(), 0) << Errors();
  EXPECT_NE(Errors().find("stopped after"), std::string::npos) << Errors();
  good.Stop();
  ::close(garbage);
  ::close(neverReads);
}

TEST_F(DevicesCli, ServesTheConfiguredNamesAndComputedTransforms) {
  std::ofstream(File("set.xml")) << testing::SmallDeviceSet("small.igs.mha");
  ASSERT_TRUE(ServeAndConnect({"--config", File("set.xml"), "--port", "0", "--repeat"}));
  IgtlClient& client = *client_;
  const std::set<std::string> served = {"ProbeToTracker", "ProbeToReference", "StylusToTracker",
                                        "Image_Reference"};
  EXPECT_EQ(Receive(client, served), served);
  ASSERT_TRUE(Signal(SIGINT));
  EXPECT_EQ(WaitForExit(), 0) << Errors();
  client.Stop();
}

// What arrived of one device name from the live simulator.
struct Arrivals {
  std::vector<double> timestamps_s;
  bool rigid = true;
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::kGray8;

  // The median interval between timestamps: the device's period, robust to a brief occlusion.
  double MedianInterval_s() const {
    std::vector<double> intervals;
    for (std::size_t i = 1; i < timestamps_s.size(); ++i) {
      intervals.push_back(timestamps_s[i] - timestamps_s[i - 1]);
    }
    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
    return intervals[intervals.size() / 2];
  }
};

void Record(const Message& message, std::map<std::string, Arrivals>* arrivals) {
  Arrivals& a = (*arrivals)[DeviceName(message)];
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    a.timestamps_s.push_back(transform->timestamp_s);
    const Eigen::Matrix3d r = transform->transform.linear();
    a.rigid = a.rigid && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-4 &&
              std::abs(r.determinant() - 1.0) < 1e-4;
  } else if (const auto* image = std::get_if<ImageMessage>(&message)) {
    a.timestamps_s.push_back(image->timestamp_s);
    a.width = image->width;
    a.height = image->height;
    a.format = image->format;
  }
}

// Receives until every name has `count` messages or the bound passes.
std::map<std::string, Arrivals> ReceiveAtLeast(IgtlClient& client,
                                               const std::vector<std::string>& names,
                                               std::size_t count) {
  std::map<std::string, Arrivals> arrivals;
  auto enough = [&] {
    for (const std::string& name : names) {
      if (arrivals[name].timestamps_s.size() < count) return false;
    }
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (!enough() && std::chrono::steady_clock::now() < deadline) {
    if (auto message = client.Pop(milliseconds(100))) Record(*message, &arrivals);
  }
  return arrivals;
}

TEST_F(DevicesCli, ServesTheLiveSimulatorEveryDeviceAtItsRate) {
  ASSERT_TRUE(
      ServeAndConnect({"--config", EMTRUST_SIMULATOR_CONFIG, "--port", "0", "--seed", "3"}));
  IgtlClient& client = *client_;
  // The device set's second PlusOpenIGTLinkServer: the laparoscope's video alone.
  const std::vector<std::uint16_t> ports = process_->Ports(2);
  ASSERT_EQ(ports.size(), 2u) << Errors();
  EXPECT_EQ(ports[0], port_);
  IgtlClientOptions videoOptions;
  videoOptions.port = ports[1];
  IgtlClient video(videoOptions);
  video.Start();
  ASSERT_TRUE(video.WaitConnected(kWait));
  // Rates from the timestamps the server stamps (each sample's own), not from arrival times.
  const std::map<std::string, double> rates_Hz = {
      {"ShaftBodyToTracker", 60.0}, {"EmBodyToTracker", 60.0},  {"LapBodyToTracker", 60.0},
      {"TelescopeToTracker", 60.0}, {"TipBodyToTracker", 60.0}, {"ShaftToEmTracker", 40.0},
      {"TipToEmTracker", 40.0},     {"Image_Image", 30.0},      {"Video_Video", 25.0}};
  std::vector<std::string> names;
  for (const auto& [name, rate] : rates_Hz) {
    if (name != "Video_Video") names.push_back(name);
  }
  std::map<std::string, Arrivals> arrivals = ReceiveAtLeast(client, names, 30);
  EXPECT_EQ(arrivals.count("Video_Video"), 0u) << "the video has a port of its own";
  std::map<std::string, Arrivals> frames = ReceiveAtLeast(video, {"Video_Video"}, 30);
  EXPECT_EQ(frames.size(), 1u) << "nothing but the video on its port";
  arrivals["Video_Video"] = frames["Video_Video"];
  video.Stop();
  for (const auto& [name, rate_Hz] : rates_Hz) {
    const Arrivals& a = arrivals[name];
    ASSERT_GE(a.timestamps_s.size(), 30u) << name << "\n" << Errors();
    EXPECT_NEAR(a.MedianInterval_s(), 1.0 / rate_Hz, 0.1 / rate_Hz) << name;
    EXPECT_TRUE(a.rigid) << name;
  }
  EXPECT_EQ(arrivals["Image_Image"].width, 820);
  EXPECT_EQ(arrivals["Image_Image"].height, 616);
  EXPECT_EQ(arrivals["Image_Image"].format, PixelFormat::kGray8);
  EXPECT_EQ(arrivals["Video_Video"].width, 720);
  EXPECT_EQ(arrivals["Video_Video"].height, 576);
  EXPECT_EQ(arrivals["Video_Video"].format, PixelFormat::kRgb8);
  EXPECT_EQ(client.stats().decodeErrors, 0u);
  ASSERT_TRUE(Signal(SIGTERM));
  EXPECT_EQ(WaitForExit(), 0) << Errors();
  client.Stop();
}

TEST_F(DevicesCli, BadInputFailsWithOneLineNamingTheProblem) {
  const std::string good = testing::SmallDeviceSet("small.igs.mha");
  std::ofstream(File("noserver.xml")) << "<PlusConfiguration version=\"2.1\"/>";
  std::ofstream(File("needle.xml"))
      << std::regex_replace(good, std::regex("StylusToTracker"), "NeedleToReference");
  std::ofstream(File("long.xml")) << std::regex_replace(good, std::regex("StylusToTracker"),
                                                        "StylusToOpticalTracker1");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--replay", File("missing.igs.mha")}, "missing.igs.mha"},
      {{"--config", File("missing.xml")}, "missing.xml"},
      {{"--config", File("noserver.xml")}, "PlusOpenIGTLinkServer"},
      {{"--config", File("needle.xml"), "--port", "0"}, "NeedleToReference"},
      {{"--config", File("long.xml")}, "20 characters"},
      {{"--port", "0"}, "--config FILE, --replay FILE or both"},
  };
  for (const auto& [arguments, mention] : cases) {
    Start(arguments);
    EXPECT_NE(WaitForExit(), 0) << mention;
    const std::string errors = Errors();
    EXPECT_NE(errors.find(mention), std::string::npos) << errors;
    EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
  }
}

}  // namespace
}  // namespace emtrust
