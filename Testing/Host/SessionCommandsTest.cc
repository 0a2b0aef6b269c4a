// A host session driven as a PlusServer is driven: PLUS 2.9's STRING commands and OpenIGTLink 3's
// COMMAND, built by hand and sent over loopback to the session's downstream server, while the
// in-process simulator streams; the ids it gives, a recording started and stopped by command, and
// PLUS's FAIL replies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "Host/OnlineSession.h"
#include "Host/SessionCommands.h"
#include "Host/SimulatorCalibration.h"
#include "IGTL/Remote/RemoteCommand.h"
#include "IO/Sequence/SequenceReader.h"
#include "Support/HandBuiltIgtl.h"
#include "Support/RawIgtlPeer.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
constexpr std::chrono::milliseconds kWait{20000};  // a bound, never a timing assertion

UpstreamSpec Simulator() {
  UpstreamSpec spec;
  spec.kind = UpstreamSpec::Kind::kSimulator;
  spec.scenario = "freehand";
  spec.seed = 5;
  spec.videoWidth_px = 320;
  spec.videoHeight_px = 240;
  return spec;
}

// The reply to the STRING command `id`: the ACK's text.
std::string StringReply(RawIgtlPeer& peer, const std::string& id) {
  const std::optional<Bytes> ack =
      peer.NextMatching([&](const Message& m) { return DeviceName(m) == "ACK_" + id; }, kWait);
  if (!ack) return "no ACK_" + id;
  return std::get<StringMessage>(Decode(*ack).message()).text;
}

std::string Ask(RawIgtlPeer& peer, const std::string& id, const std::string& xml) {
  EXPECT_TRUE(peer.Send(wire::PlusStringCommand(id, xml)));
  return StringReply(peer, id);
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Starts the session's downstream server on a free port, and connects to it.
RawIgtlPeer ListenAndConnect(OnlineSession& session) {
  session.Listen(0);
  return RawIgtlPeer::Connect(session.status().listenPort);
}

class SessionCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("emtrust_session_commands_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    ASSERT_TRUE(peer_.valid());
  }
  void TearDown() override { fs::remove_all(folder_); }

  OnlineSession session_{SimulatorCalibration(DefaultSimulatorConfig()), nullptr};
  RawIgtlPeer peer_ = ListenAndConnect(session_);
  fs::path folder_;
};

TEST_F(SessionCommands, ItListsItsDeviceAndChannelIdsAsAPlusServerDoes) {
  EXPECT_TRUE(Has(Ask(peer_, "1", R"(<Command Name="RequestChannelIds"></Command>)"),
                  R"(Message="EMTrustStream")"));
  EXPECT_TRUE(Has(Ask(peer_, "2", R"(<Command Name="RequestDeviceIds"></Command>)"),
                  R"(Message="EMTrustDevice,CaptureDevice")"));
  EXPECT_TRUE(
      Has(Ask(peer_, "3", R"(<Command Name="RequestDeviceIds" DeviceType="VirtualCapture"/>)"),
          R"(Message="CaptureDevice")"));
  const SessionStatus status = session_.status();
  EXPECT_EQ(status.commandsAnswered, 3u);
  ASSERT_EQ(status.commandLog.size(), 3u);
  EXPECT_TRUE(Has(status.commandLog[0], "RequestChannelIds 1")) << status.commandLog[0];
}

// Slicer's Plus Remote records this way: StartRecording, StopRecording, both to CaptureDevice.
TEST_F(SessionCommands, StartAndStopRecordingRecordWhatArrivesAndSayWhereToHowManyFrames) {
  session_.Connect(Simulator());
  const std::string path = (folder_ / "remote.igs.mha").string();
  const std::string started =
      Ask(peer_, "7",
          R"(<Command Name="StartRecording" CaptureDeviceId="CaptureDevice" OutputFilename=")" +
              path + R"(" EnableCompression="FALSE"/>)");
  EXPECT_TRUE(Has(started, R"(Status="SUCCESS")")) << started;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (session_.status().recordedMessages < 300 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(session_.status().recording);
  // Over header v2 this time, as an OpenIGTLink 3 client sends it: RTS_COMMAND with metadata.
  ASSERT_TRUE(peer_.Send(
      wire::Version2Command("CMD", 8, "StopRecording",
                            R"(<Command Name="StopRecording" CaptureDeviceId="CaptureDevice"/>)")));
  const std::optional<Bytes> rts = peer_.NextMatching(
      [](const Message& m) {
        const auto* c = std::get_if<CommandMessage>(&m);
        return c && c->reply && c->commandId == 8;
      },
      kWait);
  ASSERT_TRUE(rts);
  const CommandMessage reply = std::get<CommandMessage>(Decode(*rts).message());
  EXPECT_TRUE(Has(reply.text, R"(Status="SUCCESS")")) << reply.text;
  EXPECT_FALSE(session_.status().recording);
  const std::string* file = FindMetadata(reply.metadata, "OutputFilename");
  const std::string* frames = FindMetadata(reply.metadata, "NumberOfFrames");
  ASSERT_TRUE(file && frames) << reply.text;
  EXPECT_EQ(*file, path);
  const Sequence recorded = ReadSequence(path);
  EXPECT_EQ(std::to_string(recorded.frameCount()), *frames);
  EXPECT_GT(recorded.frameCount(), 20u);
  EXPECT_TRUE(Has(reply.text, std::to_string(recorded.frameCount()) + " frames to " + path))
      << reply.text;
}

TEST_F(SessionCommands, WhatItCannotDoGetsPlusServersFailReply) {
  EXPECT_TRUE(Has(Ask(peer_, "10", R"(<Command Name="StopRecording"/>)"), R"(Status="FAIL")"));
  EXPECT_TRUE(Has(Ask(peer_, "11", R"(<Command Name="StartRecording" CaptureDeviceId="Other"/>)"),
                  R"(Status="FAIL")"));
  EXPECT_TRUE(Has(Ask(peer_, "12", R"(<Command Name="StartRecording" OutputFilename="x.txt"/>)"),
                  R"(Status="FAIL")"));
  EXPECT_TRUE(
      Has(Ask(peer_, "13", R"(<Command Name="StartVolumeReconstruction"/>)"), R"(Status="FAIL")"));
  // A malformed one is skipped without an answer; the next is answered.
  ASSERT_TRUE(peer_.Send(wire::PlusStringCommand("14", "<Command Name=")));
  EXPECT_TRUE(Has(Ask(peer_, "15", R"(<Command Name="RequestChannelIds"/>)"), "SUCCESS"));
  const SessionStatus status = session_.status();
  EXPECT_EQ(status.commandsFailed, 4u);
  EXPECT_EQ(status.commandsMalformed, 1u);
  EXPECT_FALSE(status.recording);
}

}  // namespace
}  // namespace emtrust
