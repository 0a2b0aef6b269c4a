#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "DeviceTestData.h"
#include "IGTL/IgtlServer.h"
#include "IO/Sequence/SequenceWriter.h"

extern char** environ;

namespace emtrust {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kWait{10000};

// Runs OpenIGTLink's example ReceiveClient against `port`, its standard output and error (it
// prints matrices to the first, everything else to the second) into `outputPath`.
pid_t SpawnReceiveClient(std::uint16_t port, const std::string& outputPath) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outputPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const std::string portText = std::to_string(port);
  char* argv[] = {const_cast<char*>(EMTRUST_RECEIVE_CLIENT), const_cast<char*>("127.0.0.1"),
                  const_cast<char*>(portText.c_str()), nullptr};
  pid_t pid = -1;
  const int status = posix_spawn(&pid, EMTRUST_RECEIVE_CLIENT, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  return status == 0 ? pid : -1;
}

// Waits for the child to exit (it does when the server closes); kills it after the bound.
bool WaitForExit(pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return false;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The numbers printed after the first "Receiving TRANSFORM" line, up to the next blank line.
std::vector<double> TransformNumbers(const std::string& output) {
  const auto begin = output.find("Receiving TRANSFORM data type.");
  std::vector<double> numbers;
  if (begin == std::string::npos) return numbers;
  const std::string block = output.substr(begin, output.find("\n\n", begin) - begin);
  // A near-zero float prints with an exponent, e.g. -4.37114e-08.
  const std::regex number(R"(-?\d+(\.\d+)?(e[-+]?\d+)?)");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), number);
       it != std::sregex_iterator(); ++it) {
    numbers.push_back(std::stod(it->str()));
  }
  return numbers;
}

TEST(IgtlRealPeer, OpenIgtLinkExampleClientReceivesOurTransformAndImages) {
  if (std::string(EMTRUST_RECEIVE_CLIENT).empty()) {
    GTEST_SKIP() << "OpenIGTLink's ReceiveClient.cxx is not installed "
                    "(apt-get install openigtlink-examples): real-peer test skipped";
  }
  IgtlServerOptions options;
  options.port = 0;
  IgtlServer server(options);
  server.Start();
  const std::string outputPath = ::testing::TempDir() + "emtrust_receive_client.txt";
  const pid_t child = SpawnReceiveClient(server.port(), outputPath);
  ASSERT_GT(child, 0) << "could not start " << EMTRUST_RECEIVE_CLIENT;
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));

  TransformMessage pose;
  pose.deviceName = "ProbeToTracker";
  pose.transform.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // 90° about z
  pose.transform.translation() = Eigen::Vector3d(11.5, -22.25, 33.0);
  pose.timestamp_s = 1234.5;
  ImageMessage gray;
  gray.deviceName = "Image_Reference";
  gray.width = 64;
  gray.height = 48;
  gray.spacing_mm = {0.25, 0.5, 1.0};
  gray.pixels.assign(64 * 48, 7);
  ImageMessage video = gray;
  video.deviceName = "LaparoscopeVideo";
  video.format = PixelFormat::kRgb8;
  video.width = 32;
  video.height = 16;
  video.pixels.assign(32 * 16 * 3, 9);
  for (const Message& message : {Message(pose), Message(gray), Message(video)}) {
    server.Broadcast(message);
  }
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.pendingMessages == 0; }, kWait));
  server.Stop();  // the example client exits when the server closes
  ASSERT_TRUE(WaitForExit(child)) << "ReceiveClient did not exit after the server stopped";

  const std::string output = ReadAll(outputPath);
  // 1234.5 s goes through the header's 32-bit binary fraction and the example's nanoseconds.
  EXPECT_TRUE(std::regex_search(output, std::regex(R"(Time stamp: 1234\.(4999999|5000000))")))
      << output;
  const std::vector<double> m = TransformNumbers(output);
  ASSERT_EQ(m.size(), 16u) << output;
  const Eigen::Matrix4d& expected = pose.transform.matrix();
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], expected(i / 4, i % 4), 1e-4) << "element " << i;
  EXPECT_NE(output.find("Device Name           : Image_Reference"), std::string::npos) << output;
  EXPECT_NE(output.find("Dimensions            : (64, 48, 1)"), std::string::npos) << output;
  EXPECT_NE(output.find("Spacing               : (0.25, 0.5, 1)"), std::string::npos) << output;
  EXPECT_NE(output.find("Device Name           : LaparoscopeVideo"), std::string::npos) << output;
  EXPECT_NE(output.find("Dimensions            : (32, 16, 1)"), std::string::npos) << output;
}

// `emtrust devices` itself, replaying a recording through a device set, received by the example
// client: the computed ProbeToReference and the image with its calibrated spacing.
TEST(IgtlRealPeer, OpenIgtLinkExampleClientReceivesEmtrustDevices) {
  if (std::string(EMTRUST_RECEIVE_CLIENT).empty()) {
    GTEST_SKIP() << "OpenIGTLink's ReceiveClient.cxx is not installed "
                    "(apt-get install openigtlink-examples): real-peer test skipped";
  }
  const std::string folder =
      ::testing::TempDir() + "emtrust_devices_peer_" + std::to_string(getpid());
  ::mkdir(folder.c_str(), 0755);
  WriteSequence(folder + "/small.igs.mha", emtrust::testing::SmallRecording(5));
  std::string config = emtrust::testing::SmallDeviceSet("small.igs.mha");
  // Only the computed transform, so that every matrix the client prints is that one.
  config = std::regex_replace(
      config, std::regex(R"re(<Transform Name="(ProbeToTracker|StylusToTracker)"/>)re"), "");
  std::ofstream(folder + "/set.xml") << config;
  const std::string log = folder + "/devices.txt";
  const std::string command = std::string(EMTRUST_EXECUTABLE) +
                              " devices --repeat --port 0 --config " + folder + "/set.xml 2>" +
                              log + " & echo $!";
  FILE* shell = popen(command.c_str(), "r");
  int devices = 0;
  ASSERT_EQ(std::fscanf(shell, "%d", &devices), 1);
  pclose(shell);
  std::smatch match;
  const std::regex listening(R"(listening on 127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  std::string text;
  while (!std::regex_search(text = ReadAll(log), match, listening) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  ASSERT_FALSE(match.empty()) << text;
  const std::string outputPath = folder + "/receive_client.txt";
  const pid_t child = SpawnReceiveClient(std::uint16_t(std::stoi(match[1])), outputPath);
  ASSERT_GT(child, 0);
  std::string output;
  while (((output = ReadAll(outputPath)).find("Spacing") == std::string::npos ||
          output.find("Receiving TRANSFORM data type.") == std::string::npos) &&
         std::chrono::steady_clock::now() < deadline + kWait) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  ::kill(devices, SIGTERM);
  EXPECT_TRUE(WaitForExit(child)) << "ReceiveClient did not exit after the server stopped";
  output = ReadAll(outputPath);
  const std::vector<double> m = TransformNumbers(output);
  ASSERT_EQ(m.size(), 16u) << output;
  const Eigen::Matrix4d expected =
      emtrust::testing::ReferenceToTracker().inverse() * emtrust::testing::ProbeToTracker();
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], expected(i / 4, i % 4), 1e-4) << "element " << i;
  EXPECT_NE(output.find("Device Name           : Image_Reference"), std::string::npos) << output;
  EXPECT_NE(output.find("Dimensions            : (8, 6, 1)"), std::string::npos) << output;
  EXPECT_NE(output.find("Spacing               : (0.5, 0.5, 0.5)"), std::string::npos) << output;
}

}  // namespace
}  // namespace emtrust
