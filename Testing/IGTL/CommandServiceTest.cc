// The command service on a real server over loopback: PLUS 2.9's STRING commands and
// OpenIGTLink 3's COMMAND, built by hand, answered to the asking client; malformed and repeated
// ones skipped without an answer and without stopping the service.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "IGTL/Remote/CommandService.h"
#include "IGTL/Remote/IdCommands.h"
#include "Support/HandBuiltIgtl.h"
#include "Support/RawIgtlPeer.h"

namespace emtrust {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kWait{10000};  // generous bound; never a timing assertion

IgtlServerOptions AnyPort() {
  IgtlServerOptions options;
  options.port = 0;
  return options;
}

CommandDispatcher Devices() {
  CommandDispatcher dispatcher;
  AddIdCommands(&dispatcher, {{"TrackedVideoDevice", "SavedDataSource", {"TrackedVideoStream"}},
                              {"CaptureDevice", "VirtualCapture", {}}});
  return dispatcher;
}

bool IsAck(const Message& m) { return DeviceName(m).rfind("ACK_", 0) == 0; }

TEST(CommandService, StringCommandsGetStringAcksWithTheSameId) {
  IgtlServer server(AnyPort());
  server.Start();
  std::vector<std::string> log;
  std::mutex logMutex;
  CommandService service(server, Devices(), [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(logMutex);
    log.push_back(line);
  });
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand(
      "5", "<Command Name=\"RequestDeviceIds\" DeviceType=\"VirtualCapture\"></Command>")));
  const std::optional<Bytes> ack = peer.NextMatching(IsAck, kWait);
  ASSERT_TRUE(ack);
  EXPECT_EQ((*ack)[1], 1);  // header v1, as the command came
  const auto reply = std::get<StringMessage>(Decode(*ack).message());
  EXPECT_EQ(reply.deviceName, "ACK_5");
  EXPECT_NE(reply.text.find("Status=\"SUCCESS\""), std::string::npos) << reply.text;
  EXPECT_NE(reply.text.find("Message=\"CaptureDevice\""), std::string::npos) << reply.text;
  std::lock_guard<std::mutex> lock(logMutex);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("RequestDeviceIds 5 from client"), std::string::npos) << log[0];
}

TEST(CommandService, Version2CommandsGetRtsCommandsWithMetadata) {
  IgtlServer server(AnyPort());
  server.Start();
  CommandService service(server, Devices());
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(peer.Send(wire::Version2Command("Slicer", 31, "RequestChannelIds",
                                              "<Command Name=\"RequestChannelIds\"/>")));
  const std::optional<Bytes> answer = peer.NextMatching(
      [](const Message& m) { return std::holds_alternative<CommandMessage>(m); }, kWait);
  ASSERT_TRUE(answer);
  EXPECT_EQ((*answer)[1], 2);
  const auto reply = std::get<CommandMessage>(Decode(*answer).message());
  EXPECT_TRUE(reply.reply);
  EXPECT_EQ(reply.deviceName, "Slicer");
  EXPECT_EQ(reply.commandId, 31u);
  EXPECT_EQ(*FindMetadata(reply.metadata, "TrackedVideoStream"), "TrackedVideoStream");
  EXPECT_EQ(*FindMetadata(reply.metadata, "Status"), "SUCCESS");
}

TEST(CommandService, UnknownGetsFailMalformedAndRepeatedAreSkippedAndTheNextAnswered) {
  IgtlServer server(AnyPort());
  server.Start();
  CommandService service(server, Devices());
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("1", "<Command Name=\"ReconstructVolume\"/>")));
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("2", "<Command Name=")));  // malformed
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("x", "<Command Name=\"RequestDeviceIds\"/>")));
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("1", "<Command Name=\"RequestDeviceIds\"/>")));
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("3", "<Command Name=\"RequestDeviceIds\"/>")));
  std::vector<StringMessage> acks;
  while (acks.size() < 2) {
    const std::optional<Bytes> ack = peer.NextMatching(IsAck, kWait);
    ASSERT_TRUE(ack);
    acks.push_back(std::get<StringMessage>(Decode(*ack).message()));
  }
  EXPECT_EQ(acks[0].deviceName, "ACK_1");
  EXPECT_NE(acks[0].text.find("Status=\"FAIL\""), std::string::npos);
  EXPECT_NE(acks[0].text.find("unknown command"), std::string::npos) << acks[0].text;
  EXPECT_EQ(acks[1].deviceName, "ACK_3");  // 2 and x malformed, the second 1 a repeat
  const CommandServiceStats stats = service.stats();
  EXPECT_EQ(stats.answered, 2u);
  EXPECT_EQ(stats.failed, 1u);
  EXPECT_EQ(stats.malformed, 2u);
  EXPECT_EQ(stats.repeated, 1u);
  EXPECT_FALSE(peer.NextMatching(IsAck, milliseconds(200)));  // nothing more came
}

TEST(CommandService, EachClientGetsItsOwnAnswersOnly) {
  IgtlServer server(AnyPort());
  server.Start();
  CommandService service(server, Devices());
  RawIgtlPeer first = RawIgtlPeer::Connect(server.port());
  RawIgtlPeer second = RawIgtlPeer::Connect(server.port());
  // The same id from two clients: each is a command of its own.
  ASSERT_TRUE(first.Send(wire::PlusStringCommand("8", "<Command Name=\"RequestChannelIds\"/>")));
  ASSERT_TRUE(second.Send(wire::PlusStringCommand("8", "<Command Name=\"RequestDeviceIds\"/>")));
  const std::optional<Bytes> one = first.NextMatching(IsAck, kWait);
  const std::optional<Bytes> two = second.NextMatching(IsAck, kWait);
  ASSERT_TRUE(one && two);
  EXPECT_NE(std::get<StringMessage>(Decode(*one).message()).text.find("TrackedVideoStream"),
            std::string::npos);
  EXPECT_NE(std::get<StringMessage>(Decode(*two).message()).text.find("CaptureDevice"),
            std::string::npos);
  EXPECT_FALSE(first.NextMatching(IsAck, milliseconds(200)));
}

TEST(CommandService, ASlowHandlerDoesNotHoldUpTheStream) {
  IgtlServer server(AnyPort());
  server.Start();
  std::atomic<bool> release{false};
  CommandDispatcher dispatcher;
  dispatcher.Add("Slow", [&](const RemoteCommand&) {
    while (!release) std::this_thread::sleep_for(milliseconds(5));
    return CommandReply::Success("done");
  });
  CommandService service(server, std::move(dispatcher));
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("1", "<Command Name=\"Slow\"/>")));
  ASSERT_TRUE(
      server.WaitFor([](const IgtlServerStats& s) { return s.receivedMessages == 1; }, kWait));
  server.Broadcast(StringMessage{"Stream", 0.0, "still flowing"});
  EXPECT_TRUE(peer.NextMatching([](const Message& m) { return DeviceName(m) == "Stream"; }, kWait));
  release = true;
  EXPECT_TRUE(peer.NextMatching(IsAck, kWait));
}

}  // namespace
}  // namespace emtrust
