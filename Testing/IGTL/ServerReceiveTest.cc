// What clients send to an IgtlServer (header v1 and v2, built by hand) reaches its receive
// handler, and SendTo answers one client alone; the upstream client takes header v2 as well.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <vector>

#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "Support/HandBuiltIgtl.h"
#include "Support/RawIgtlPeer.h"

namespace emtrust {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kWait{10000};  // generous bound; never a timing assertion

// Collects what the handler is given, from the server's thread.
class Inbox {
 public:
  ReceiveHandler Handler() {
    return [this](IgtlClientId client, Message message) {
      std::lock_guard<std::mutex> lock(mutex_);
      received_.push_back({client, std::move(message)});
      changed_.notify_all();
    };
  }
  bool WaitFor(std::size_t count) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, kWait, [&] { return received_.size() >= count; });
  }
  std::vector<std::pair<IgtlClientId, Message>> Received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::pair<IgtlClientId, Message>> received_;
};

IgtlServerOptions AnyPort() {
  IgtlServerOptions options;
  options.port = 0;
  return options;
}

Eigen::Matrix4d Shifted(double x) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 3) = x;
  return m;
}

TEST(IgtlServerReceive, HeaderV1AndV2MessagesReachTheHandlerWithTheirMetadata) {
  IgtlServer server(AnyPort());
  Inbox inbox;
  server.SetReceiveHandler(inbox.Handler());
  server.Start();
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(peer.valid());
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("1", "<Command Name=\"RequestChannelIds\"/>")));
  ASSERT_TRUE(peer.Send(
      wire::Message(2, "TRANSFORM", "StylusToTracker", 10.0,
                    wire::Version2Body(wire::TransformContent(Shifted(7.0)),
                                       {{"TransformStatus", "OK"}, {"MRMLNodeName", "Stylus"}}))));
  ASSERT_TRUE(inbox.WaitFor(2));
  const auto received = inbox.Received();
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].first, received[1].first);  // one client, one id
  const auto& command = std::get<StringMessage>(received[0].second);
  EXPECT_EQ(command.deviceName, "CMD_1");
  EXPECT_EQ(command.text, "<Command Name=\"RequestChannelIds\"/>");
  const auto& pose = std::get<TransformMessage>(received[1].second);
  EXPECT_NEAR(pose.transform.translation().x(), 7.0, 1e-6);
  EXPECT_EQ(pose.metadata, (Metadata{{"TransformStatus", "OK"}, {"MRMLNodeName", "Stylus"}}));
  EXPECT_EQ(server.stats().receivedMessages, 2u) << "counted before the handler sees them";
}

TEST(IgtlServerReceive, AnAnswerGoesToTheAskingClientOnlyAndBroadcastsToAll) {
  IgtlServer server(AnyPort());
  server.SetReceiveHandler([&server](IgtlClientId client, Message message) {
    const auto* text = std::get_if<StringMessage>(&message);
    if (text) server.SendTo(client, StringMessage{"ACK_" + text->deviceName.substr(4), 0.0, "ok"});
  });
  server.Start();
  RawIgtlPeer asking = RawIgtlPeer::Connect(server.port());
  RawIgtlPeer other = RawIgtlPeer::Connect(server.port());
  ASSERT_TRUE(
      server.WaitFor([](const IgtlServerStats& s) { return s.connectedClients == 2; }, kWait));
  ASSERT_TRUE(asking.Send(wire::PlusStringCommand("9", "<Command Name=\"X\"/>")));
  const auto isAck = [](const Message& m) { return DeviceName(m) == "ACK_9"; };
  ASSERT_TRUE(asking.NextMatching(isAck, kWait));
  server.Broadcast(StringMessage{"After", 0.0, "all"});
  // The other client sees the broadcast and nothing before it.
  const std::optional<Bytes> first = other.NextMessage(kWait);
  ASSERT_TRUE(first);
  EXPECT_EQ(DeviceName(Decode(*first).message()), "After");
}

TEST(IgtlServerReceive, SendToAClientThatLeftSaysSo) {
  IgtlServer server(AnyPort());
  Inbox inbox;
  server.SetReceiveHandler(inbox.Handler());
  server.Start();
  {
    RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
    ASSERT_TRUE(peer.Send(wire::PlusStringCommand("1", "<Command/>")));
    ASSERT_TRUE(inbox.WaitFor(1));
  }
  const IgtlClientId gone = inbox.Received()[0].first;
  ASSERT_TRUE(
      server.WaitFor([](const IgtlServerStats& s) { return s.connectedClients == 0; }, kWait));
  EXPECT_FALSE(server.SendTo(gone, StringMessage{"ACK_1", 0.0, "late"}));
}

TEST(IgtlServerReceive, ABadMessageIsCountedAndSaidAndTheClientStaysConnected) {
  IgtlServer server(AnyPort());
  Inbox inbox;
  server.SetReceiveHandler(inbox.Handler());
  server.Start();
  RawIgtlPeer peer = RawIgtlPeer::Connect(server.port());
  wire::Bytes bad =
      wire::Message(2, "TRANSFORM", "StylusToTracker", 0.0,
                    wire::Version2Body(wire::TransformContent(Shifted(1.0)), {{"Key", "v", 1015}}));
  ASSERT_TRUE(peer.Send(bad));
  ASSERT_TRUE(peer.Send(wire::PlusStringCommand("2", "<Command/>")));
  ASSERT_TRUE(inbox.WaitFor(1));
  const IgtlServerStats stats = server.stats();
  EXPECT_EQ(stats.rejectedInputs, 1u);
  EXPECT_NE(stats.lastRejectedInput.find("encoding"), std::string::npos) << stats.lastRejectedInput;
  EXPECT_EQ(stats.connectedClients, 1u);
}

TEST(IgtlClientVersion2, AnUpstreamSendingHeaderV2IsReadWithItsMetadata) {
  RawIgtlListener upstream;
  IgtlClientOptions options;
  options.port = upstream.port();
  IgtlClient client(options);
  client.Start();
  RawIgtlPeer served = upstream.Accept(kWait);
  ASSERT_TRUE(served.valid());
  const std::vector<std::uint8_t> pixels(64 * 64, 9);
  wire::Bytes stream = wire::Message(
      2, "TRANSFORM", "ProbeToTracker", 1.0,
      wire::Version2Body(wire::TransformContent(Shifted(3.0)), {{"TransformStatus", "OK"}}));
  const wire::Bytes image = wire::Message(
      2, "IMAGE", "Image_Reference", 1.0,
      wire::Version2Body(wire::ImageContent(64, 64, 0.1f, pixels), {{"Probe", "L14-5"}}, 0, 4));
  // Large enough to be decoded aside, on the client's second thread.
  const wire::Bytes big = wire::Message(
      2, "IMAGE", "Image_Reference", 2.0,
      wire::Version2Body(wire::ImageContent(300, 300, 0.1f, std::vector<std::uint8_t>(90000, 5)),
                         {{"Frame", "2"}}));
  stream.insert(stream.end(), image.begin(), image.end());
  stream.insert(stream.end(), big.begin(), big.end());
  ASSERT_TRUE(served.Send(stream));
  std::vector<Message> got;
  while (got.size() < 3) {
    std::optional<Message> next = client.Pop(kWait);
    ASSERT_TRUE(next) << client.stats().lastError;
    got.push_back(std::move(*next));
  }
  EXPECT_EQ(std::get<TransformMessage>(got[0]).metadata, (Metadata{{"TransformStatus", "OK"}}));
  EXPECT_EQ(std::get<ImageMessage>(got[1]).pixels, pixels);
  EXPECT_EQ(std::get<ImageMessage>(got[1]).metadata, (Metadata{{"Probe", "L14-5"}}));
  EXPECT_EQ(std::get<ImageMessage>(got[2]).width, 300);
  EXPECT_EQ(std::get<ImageMessage>(got[2]).metadata, (Metadata{{"Frame", "2"}}));
  EXPECT_EQ(client.stats().decodeErrors, 0u);
}

}  // namespace
}  // namespace emtrust
