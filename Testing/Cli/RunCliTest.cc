// `emtrust run` as a user runs it: the real binaries on loopback, port 0, bounded waits.
// Upstream is `emtrust devices` replaying an `emtrust simulate` recording (killed and
// restarted), or a server in this test that sends malformed messages; downstream our client
// and a client that sends garbage; the recording survives kill -9.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <thread>

#include "ChildProcess.h"
#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "IO/Sequence/SequenceReader.h"
#include "Report/TrustStatus.h"
#include "Support/HandBuiltIgtl.h"
#include "Support/RawIgtlPeer.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
constexpr milliseconds kWait{20000};

using Process = testing::ChildProcess;

// The state of an EMTrustStatus text, read as `emtrust report` reads it; empty when it is not one.
std::string StateOf(const std::string& json) {
  std::string error;
  const std::optional<TrustStatus> status = ParseTrustStatus(json, &error);
  return status ? ToString(status->state) : "";
}

// Pops until a status whose state satisfies `wanted` arrives; its text, or empty after the bound.
template <class Wanted>
std::string WaitForStatus(IgtlClient& client, Wanted wanted,
                          std::set<std::string>* names = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline) {
    std::optional<Message> message = client.Pop(milliseconds(100));
    if (!message) continue;
    if (names) names->insert(DeviceName(*message));
    const auto* text = std::get_if<StringMessage>(&*message);
    if (text && text->deviceName == "EMTrustStatus" && wanted(StateOf(text->text)))
      return text->text;
  }
  return "";
}

class RunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_run_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    Process simulate({"simulate", "--scenario", "freehand", "--duration", "6", "--output",
                      File("f.igs.mha"), "--truth-calibration", File("t.xml")},
                     folder_ / "simulate.txt");
    ASSERT_EQ(simulate.Wait(), 0) << simulate.Errors();
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }
  std::unique_ptr<Process> Devices(const std::string& port) {
    return std::make_unique<Process>(
        std::vector<std::string>{"devices", "--replay", File("f.igs.mha"), "--port", port,
                                 "--repeat"},
        folder_ / "devices.txt");
  }
  std::unique_ptr<Process> Run(std::uint16_t upstream, const std::string& record = "") {
    std::vector<std::string> arguments = {
        "run",           "--upstream", "127.0.0.1:" + std::to_string(upstream), "--listen", "0",
        "--calibration", File("t.xml")};
    if (!record.empty()) arguments.insert(arguments.end(), {"--record", record});
    return std::make_unique<Process>(arguments, folder_ / "run.txt");
  }
  static std::unique_ptr<IgtlClient> Connect(std::uint16_t port) {
    IgtlClientOptions options;
    options.port = port;
    auto client = std::make_unique<IgtlClient>(options);
    client->Start();
    EXPECT_TRUE(client->WaitConnected(kWait));
    return client;
  }

  fs::path folder_;
};

const auto kKnown = [](const std::string& s) { return s == "OK" || s == "DISTORTED"; };
const auto kUnknown = [](const std::string& s) { return s == "UNKNOWN"; };

TEST_F(RunCli, ServesResultsGoesUnknownWhenUpstreamDiesRecoversAndRecordsThroughKill9) {
  auto devices = Devices("0");
  const std::uint16_t upstreamPort = devices->Port();
  ASSERT_NE(upstreamPort, 0) << devices->Errors();
  auto run = Run(upstreamPort, File("rec.igs.mha"));
  const std::uint16_t port = run->Port();
  ASSERT_NE(port, 0) << run->Errors();
  auto client = Connect(port);

  std::set<std::string> names;
  const std::string first = WaitForStatus(*client, kKnown, &names);
  ASSERT_FALSE(first.empty()) << run->Errors();
  EXPECT_NE(first.find("\"DistrustTranslation_mm\": "), std::string::npos) << first;
  WaitForStatus(*client, kKnown, &names);
  for (const char* name :
       {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
  EXPECT_EQ(names.count("TipVisionToTracker"), 0u) << "no laparoscope frames come upstream";

  devices->Kill(SIGKILL);
  const std::string unknown = WaitForStatus(*client, kUnknown);
  ASSERT_FALSE(unknown.empty()) << run->Errors();
  // The first UNKNOWN says how long the streams had been silent: never less than the 0.25 s
  // limit. How soon after it UNKNOWN comes is a matter of the stepped-clock pipeline tests
  // (OnlinePipelineTest), not of wall time on a loaded machine.
  std::smatch silence;
  ASSERT_TRUE(std::regex_search(unknown, silence, std::regex(R"(silent for ([0-9.]+) s)")))
      << unknown;
  EXPECT_GE(std::stod(silence[1]), 0.25) << unknown;

  devices = Devices(std::to_string(upstreamPort));
  ASSERT_EQ(devices->Port(), upstreamPort) << devices->Errors();
  EXPECT_FALSE(WaitForStatus(*client, kKnown).empty()) << run->Errors();
  client->Stop();

  // Record for longer than the header interval, then die without warning.
  std::this_thread::sleep_for(milliseconds(1500));
  run->Kill(SIGKILL);
  const Sequence recorded = ReadSequence(File("rec.igs.mha"));
  EXPECT_GT(recorded.frameCount(), 20u);  // 40 Hz EM samples, the last second lost at most
  EXPECT_FALSE(recorded.TransformNames().empty());
}

// The distrust values of the first `count` evaluated EM samples `client` receives (statuses
// whose Distrust is a number), in order; fewer after the bound.
std::vector<double> CollectDistrust(IgtlClient& client, std::size_t count) {
  std::vector<double> values;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  std::string error;
  while (values.size() < count && std::chrono::steady_clock::now() < deadline) {
    std::optional<Message> message = client.Pop(milliseconds(100));
    const auto* text = message ? std::get_if<StringMessage>(&*message) : nullptr;
    if (!text || text->deviceName != "EMTrustStatus") continue;
    const std::optional<TrustStatus> status = ParseTrustStatus(text->text, &error);
    if (status && !std::isnan(status->distrust)) values.push_back(status->distrust);
  }
  return values;
}

// The share of `replayed` that equals `live` within `tolerance`, at the best shift of one against
// the other (the recording starts when `run` connected, a few samples after its first results).
double BestMatchShare(const std::vector<double>& live, const std::vector<double>& replayed,
                      double tolerance) {
  int best = 0;
  const int n = static_cast<int>(live.size());
  for (int shift = -n; shift < n; ++shift) {
    int matches = 0;
    for (int i = 0; i < static_cast<int>(replayed.size()); ++i) {
      const int j = i + shift;
      if (j >= 0 && j < n && std::abs(live[j] - replayed[i]) <= tolerance) ++matches;
    }
    best = std::max(best, matches);
  }
  return replayed.empty() ? 0.0 : static_cast<double>(best) / replayed.size();
}

// What `run --record` wrote, replayed by `devices --replay` into another `run`, gives the same
// distrust sample for sample: the recording keeps every message with its own timestamp, and the
// replay re-stamps them all by one offset. Equal within 1e-5: the file holds the matrices with
// the digits PLUS writes.
TEST_F(RunCli, ARecordingReplaysIntoRunWithTheLiveResults) {
  auto devices = Devices("0");
  const std::uint16_t upstreamPort = devices->Port();
  ASSERT_NE(upstreamPort, 0) << devices->Errors();
  auto live = Run(upstreamPort, File("live.igs.mha"));
  const std::uint16_t livePort = live->Port();
  ASSERT_NE(livePort, 0) << live->Errors();
  auto liveClient = Connect(livePort);
  const std::vector<double> liveDistrust = CollectDistrust(*liveClient, 120);
  ASSERT_EQ(liveDistrust.size(), 120u) << live->Errors();
  live->Kill(SIGTERM);
  devices->Kill(SIGKILL);

  auto replay = std::make_unique<Process>(
      std::vector<std::string>{"devices", "--replay", File("live.igs.mha"), "--port", "0"},
      folder_ / "replay.txt");
  const std::uint16_t replayPort = replay->Port();
  ASSERT_NE(replayPort, 0) << replay->Errors();
  auto again = Run(replayPort);
  const std::uint16_t againPort = again->Port();
  ASSERT_NE(againPort, 0) << again->Errors();
  auto againClient = Connect(againPort);
  const std::vector<double> replayed = CollectDistrust(*againClient, 80);
  ASSERT_GE(replayed.size(), 60u) << again->Errors();
  const double share = BestMatchShare(liveDistrust, replayed, 1e-5);
  std::printf("replayed distrust equal to live (1e-5): %.1f %% of %zu samples\n", 100 * share,
              replayed.size());
  EXPECT_GE(share, 0.95);
}

// Encoded `message` with one byte of its body changed: the CRC no longer matches.
std::shared_ptr<const Bytes> WithBadCrc(const Message& message) {
  Bytes bytes = Encode(message);
  bytes.back() ^= 0x5a;
  return std::make_shared<const Bytes>(std::move(bytes));
}

std::shared_ptr<const Bytes> WithBodySize(const Message& message, std::uint64_t size) {
  Bytes bytes = Encode(message);
  for (int i = 0; i < 8; ++i) bytes[42 + i] = std::uint8_t(size >> (8 * (7 - i)));
  return std::make_shared<const Bytes>(std::move(bytes));
}

TEST_F(RunCli, MalformedInputFromEitherSideIsSkippedOrClosedNeverACrash) {
  IgtlServerOptions options;
  options.port = 0;
  IgtlServer upstream(options);
  upstream.Start();
  auto run = Run(upstream.port());
  const std::uint16_t port = run->Port();
  ASSERT_NE(port, 0) << run->Errors();
  ASSERT_TRUE(
      upstream.WaitFor([](const IgtlServerStats& s) { return s.connectedClients == 1; }, kWait));
  auto client = Connect(port);
  const int garbage = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(garbage, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const std::string noise(300, 'x');
  EXPECT_EQ(::send(garbage, noise.data(), noise.size(), MSG_NOSIGNAL), 300);

  const TransformMessage good{"ShaftToEmTracker", Rigid3::Identity(), 1.0};
  Eigen::Matrix4d nan = Eigen::Matrix4d::Identity();
  nan(0, 3) = std::nan("");
  StringMessage unknownType{"Thing", 1.0, "x"};
  Bytes unknown = Encode(unknownType);
  std::memcpy(unknown.data() + 2, "NOTATYPE\0\0\0\0", 12);
  ImageMessage image;
  image.deviceName = "Image_Image";
  image.width = 4;
  image.height = 4;
  image.pixels.assign(16, 7);
  for (int round = 0; round < 3; ++round) {
    upstream.Broadcast(WithBadCrc(good));
    upstream.Broadcast(std::make_shared<const Bytes>(unknown));
    upstream.Broadcast(WithBodySize(image, 15));  // one pixel short of its size
    upstream.Broadcast(good);
  }
  Bytes nanBytes = Encode(good);
  // The matrix's first translation float, as the codec lays it out, set to NaN.
  const float quietNan = std::nanf("");
  std::memcpy(nanBytes.data() + 58 + 36, &quietNan, 4);
  upstream.Broadcast(std::make_shared<const Bytes>(nanBytes));
  upstream.Broadcast(WithBodySize(good, std::uint64_t(1) << 40));  // over the limit: closed
  // Still serving: the states keep coming (UNKNOWN, the optical bodies never came).
  EXPECT_FALSE(WaitForStatus(*client, kUnknown).empty()) << run->Errors();
  ASSERT_TRUE(
      upstream.WaitFor([](const IgtlServerStats& s) { return s.acceptedClients >= 2; }, kWait))
      << "run reconnects after the oversized message closed the connection";
  EXPECT_FALSE(WaitForStatus(*client, kUnknown).empty());
  run->Kill(SIGTERM);
  const std::string errors = run->Errors();
  EXPECT_NE(errors.find("skipped"), std::string::npos) << errors;
  EXPECT_EQ(errors.find("emtrust: "), std::string::npos) << errors;
  ::close(garbage);
  client->Stop();
  upstream.Stop();
}

TEST_F(RunCli, BadArgumentsFailWithOneLine) {
  for (const auto& [arguments, mention] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"run", "--upstream", "nohost", "--listen", "0", "--calibration", File("t.xml")},
            "HOST:PORT"},
           {{"run", "--upstream", "127.0.0.1:1", "--listen", "0", "--calibration",
             File("nothing.xml")},
            "nothing.xml"}}) {
    Process run(arguments, folder_ / "bad.txt");
    EXPECT_NE(run.Wait(), 0);
    const std::string errors = run.Errors();
    EXPECT_NE(errors.find(mention), std::string::npos) << errors;
    EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
  }
}

// Slicer's Plus Remote records through run as through a PlusServer: StartRecording and
// StopRecording as PLUS 2.9 sends them (STRING CMD_<id>), the ACKs, the file, and run's log.
TEST_F(RunCli, PlusRemoteControlStartsAndStopsARecordingAndRunSaysSo) {
  auto devices = Devices("0");
  const std::uint16_t upstreamPort = devices->Port();
  ASSERT_NE(upstreamPort, 0) << devices->Errors();
  auto run = Run(upstreamPort);
  const std::uint16_t port = run->Port();
  ASSERT_NE(port, 0) << run->Errors();
  RawIgtlPeer peer = RawIgtlPeer::Connect(port);
  const auto ack = [&](const std::string& id, const std::string& xml) {
    EXPECT_TRUE(peer.Send(wire::PlusStringCommand(id, xml)));
    const std::optional<Bytes> reply =
        peer.NextMatching([&](const Message& m) { return DeviceName(m) == "ACK_" + id; }, kWait);
    return reply ? std::get<StringMessage>(Decode(*reply).message()).text : "no reply";
  };
  const std::string path = File("remote.igs.mha");
  const std::string started =
      ack("1", R"(<Command Name="StartRecording" OutputFilename=")" + path + R"("></Command>)");
  EXPECT_NE(started.find(R"(Status="SUCCESS")"), std::string::npos) << started;
  auto client = Connect(port);
  ASSERT_FALSE(WaitForStatus(*client, kKnown).empty()) << run->Errors();
  const std::string stopped = ack("2", R"(<Command Name="StopRecording"></Command>)");
  EXPECT_NE(stopped.find(R"(Status="SUCCESS")"), std::string::npos) << stopped;
  const Sequence recorded = ReadSequence(path);
  EXPECT_GT(recorded.frameCount(), 0u);
  EXPECT_NE(stopped.find(std::to_string(recorded.frameCount()) + " frames to " + path),
            std::string::npos)
      << stopped;
  const std::string unknown = ack("3", R"(<Command Name="StartVolumeReconstruction"/>)");
  EXPECT_NE(unknown.find(R"(Status="FAIL")"), std::string::npos) << unknown;
  run->Kill(SIGTERM);
  const std::string log = run->Errors();
  EXPECT_NE(log.find("remote control: StartRecording 1 from"), std::string::npos) << log;
  EXPECT_NE(log.find("remote control: StopRecording 2 from"), std::string::npos) << log;
}

}  // namespace
}  // namespace emtrust
