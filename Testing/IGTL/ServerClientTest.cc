#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "IGTL/MessageFramer.h"

namespace emtrust {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kWait{10000};  // generous bound; never a timing assertion

TransformMessage Numbered(int i) {
  TransformMessage m;
  m.deviceName = "ToolToTracker";
  m.transform.translation() = Eigen::Vector3d(i, 0.5 * i, -i);
  m.timestamp_s = 1000.0 + i;
  return m;
}

ImageMessage Frame(int width, int height, int index) {
  ImageMessage image;
  image.deviceName = "Image_Reference";
  image.width = width;
  image.height = height;
  image.timestamp_s = 2000.0 + index;
  image.pixels.assign(static_cast<std::size_t>(width * height), static_cast<uint8_t>(index));
  return image;
}

IgtlClientOptions ClientOf(const IgtlServer& server) {
  IgtlClientOptions options;
  options.port = server.port();
  options.maxQueued = 4096;
  return options;
}

std::vector<std::unique_ptr<IgtlClient>> StartClients(const IgtlServer& server, int count) {
  std::vector<std::unique_ptr<IgtlClient>> clients;
  for (int c = 0; c < count; ++c) {
    clients.push_back(std::make_unique<IgtlClient>(ClientOf(server)));
    clients.back()->Start();
  }
  return clients;
}

// A raw loopback socket, for peers that misbehave on purpose.
int RawConnect(std::uint16_t port, int receiveBuffer = 0) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (receiveBuffer > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receiveBuffer, sizeof(int));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  return fd;
}

IgtlServerOptions AnyPort(std::size_t queue) {
  IgtlServerOptions options;
  options.port = 0;
  options.maxQueuedPerClient = queue;
  return options;
}

TEST(IgtlServerClient, TenClientsEachReceiveAThousandTransformsAndTheImagesInOrder) {
  IgtlServer server(AnyPort(4096));
  server.Start();
  const std::vector<std::unique_ptr<IgtlClient>> clients = StartClients(server, 10);
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 10; }, kWait));
  for (int i = 0; i < 1000; ++i) {
    server.Broadcast(Numbered(i));
    if (i % 200 == 0) server.Broadcast(Frame(64, 48, i / 200));
  }
  for (auto& client : clients) {
    int transforms = 0;
    int images = 0;
    while (transforms < 1000 || images < 5) {
      auto message = client->Pop(kWait);
      ASSERT_TRUE(message.has_value()) << transforms << " transforms, " << images << " images";
      if (auto* t = std::get_if<TransformMessage>(&*message)) {
        ASSERT_EQ(t->deviceName, "ToolToTracker");
        ASSERT_NEAR(t->transform.translation().x(), transforms, 1e-3);
        ++transforms;
      } else {
        const auto& image = std::get<ImageMessage>(*message);
        EXPECT_EQ(image.width, 64);
        EXPECT_EQ(image.height, 48);
        EXPECT_EQ(image.pixels.front(), images);
        ++images;
      }
    }
    EXPECT_EQ(client->stats().droppedMessages, 0u);
    EXPECT_EQ(client->stats().decodeErrors, 0u);
  }
  EXPECT_EQ(server.stats().droppedMessages, 0u);
}

// The load: 250 Hz tracking and 25 fps 720x576 RGB video, paced in real time for 2 s, to
// 10 clients that each drain on their own thread as a host would. Keeping up means that no queue
// on either side overflows (the server's holds 256 messages per client, about a second of this
// stream) and that every client ends with every message, in order.
TEST(IgtlServerClient, TenClientsKeepUpWith250HzTrackingAnd25FpsVideo) {
  constexpr int kTransforms = 500, kTransformsPerFrame = 10;
  constexpr int kFrames = kTransforms / kTransformsPerFrame;
  IgtlServer server(AnyPort(256));
  server.Start();
  const std::vector<std::unique_ptr<IgtlClient>> clients = StartClients(server, 10);
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 10; }, kWait));
  std::vector<int> transforms(10, 0), frames(10, 0), outOfOrder(10, 0);
  std::vector<std::thread> drains;
  for (int c = 0; c < 10; ++c) {
    drains.emplace_back([&, c] {
      while (transforms[c] < kTransforms || frames[c] < kFrames) {
        const auto message = clients[c]->Pop(kWait);
        if (!message) return;
        if (const auto* t = std::get_if<TransformMessage>(&*message)) {
          outOfOrder[c] += std::abs(t->transform.translation().x() - transforms[c]) > 1e-3;
          ++transforms[c];
        } else {
          const auto& image = std::get<ImageMessage>(*message);
          outOfOrder[c] += image.pixels[0] != static_cast<std::uint8_t>(frames[c]);
          ++frames[c];
        }
      }
    });
  }
  ImageMessage video = Frame(720, 576, 0);
  video.format = PixelFormat::kRgb8;
  video.pixels.resize(720 * 576 * 3);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kTransforms; ++i) {
    std::this_thread::sleep_until(start + std::chrono::microseconds(4000 * i));  // 250 Hz
    server.Broadcast(Numbered(i));
    if (i % kTransformsPerFrame == 0) {
      std::fill(video.pixels.begin(), video.pixels.end(),
                static_cast<std::uint8_t>(i / kTransformsPerFrame));
      server.Broadcast(video);
    }
  }
  for (std::thread& drain : drains) drain.join();
  for (int c = 0; c < 10; ++c) {
    EXPECT_EQ(transforms[c], kTransforms) << "client " << c;
    EXPECT_EQ(frames[c], kFrames) << "client " << c;
    EXPECT_EQ(outOfOrder[c], 0) << "client " << c;
    EXPECT_EQ(clients[c]->stats().droppedMessages, 0u) << "client " << c;
  }
  EXPECT_EQ(server.stats().droppedMessages, 0u);
}

// Large messages are decoded on the client's second thread, small ones at once, but a device's
// messages keep their order: each 120 kB frame is followed by a STRING of the same device, which
// must not overtake it, and by a transform of another device, which may.
TEST(IgtlServerClient, MessagesOfOneDeviceStayInOrderWhateverTheirSizes) {
  constexpr int kRounds = 60;
  IgtlServer server(AnyPort(4096));
  server.Start();
  IgtlClient client(ClientOf(server));
  client.Start();
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  for (int i = 0; i < kRounds; ++i) {
    server.Broadcast(Frame(400, 300, i));
    server.Broadcast(StringMessage{"Image_Reference", 3000.0 + i, std::to_string(i)});
    server.Broadcast(Numbered(i));
  }
  std::vector<std::string> imageDevice;  // "image i" and "text i" as popped
  std::vector<int> transforms;
  for (int popped = 0; popped < 3 * kRounds; ++popped) {
    const auto message = client.Pop(kWait);
    ASSERT_TRUE(message.has_value()) << popped << " popped";
    if (const auto* image = std::get_if<ImageMessage>(&*message)) {
      imageDevice.push_back("image " + std::to_string(image->pixels[0]));
    } else if (const auto* text = std::get_if<StringMessage>(&*message)) {
      imageDevice.push_back("text " + text->text);
    } else {
      transforms.push_back(
          int(std::lround(std::get<TransformMessage>(*message).transform.translation().x())));
    }
  }
  std::vector<std::string> sent;
  std::vector<int> numbers;
  for (int i = 0; i < kRounds; ++i) {
    sent.push_back("image " + std::to_string(i));
    sent.push_back("text " + std::to_string(i));
    numbers.push_back(i);
  }
  EXPECT_EQ(imageDevice, sent);
  EXPECT_EQ(transforms, numbers);
  EXPECT_EQ(client.stats().droppedMessages, 0u);
}

// A frame that fails its CRC on the decoding thread is counted, and the stream goes on.
TEST(IgtlServerClient, ALargeMessageFailingItsCrcIsCountedAndWhatFollowsArrives) {
  IgtlServer server(AnyPort(64));
  server.Start();
  IgtlClient client(ClientOf(server));
  client.Start();
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  auto corrupt = std::make_shared<Bytes>(Encode(Frame(400, 300, 1)));
  corrupt->back() ^= 0x40;
  server.Broadcast(corrupt);
  server.Broadcast(Frame(400, 300, 2));
  server.Broadcast(Numbered(3));
  std::vector<int> received;
  for (int i = 0; i < 2; ++i) {
    const auto message = client.Pop(kWait);
    ASSERT_TRUE(message.has_value());
    const auto* image = std::get_if<ImageMessage>(&*message);
    received.push_back(image ? image->pixels[0] : 3);
  }
  std::sort(received.begin(), received.end());  // the transform may overtake the frame
  EXPECT_EQ(received, (std::vector<int>{2, 3}));
  EXPECT_EQ(client.stats().decodeErrors, 1u);
  EXPECT_NE(client.stats().lastError.find("CRC"), std::string::npos) << client.stats().lastError;
}

// What a raw client reads once it starts reading, `count` messages, each as "frame N" (an
// IMAGE's first pixel) or "text T".
std::vector<std::string> ReadAsWords(int fd, std::size_t count) {
  MessageFramer framer;
  std::vector<std::string> words;
  std::uint8_t buffer[65536];
  while (words.size() < count) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    framer.Append(buffer, static_cast<std::size_t>(n));
    while (auto result = framer.Next()) {
      if (!result->ok()) return words;
      if (const auto* image = std::get_if<ImageMessage>(&result->message())) {
        words.push_back("frame " + std::to_string(image->pixels[0]));
      } else {
        words.push_back("text " + std::get<StringMessage>(result->message()).text);
      }
    }
  }
  return words;
}

// Three 9 MB frames queued for a client that has not read yet (the first one is being sent, or
// about to be), then a status, then a STRING of the frames' own device: the status goes ahead of
// the frames not yet begun, the STRING follows its device's frames.
std::vector<std::string> SentToAClientThatReadsLate(std::size_t smallMessageBytes) {
  IgtlServerOptions options = AnyPort(64);
  options.smallMessageBytes = smallMessageBytes;
  IgtlServer server(options);
  server.Start();
  const int fd = RawConnect(server.port(), 4096);
  EXPECT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  // Encoded first and broadcast at once: far more than the socket buffers hold.
  std::vector<std::shared_ptr<const Bytes>> messages;
  for (int i = 1; i <= 3; ++i)
    messages.push_back(std::make_shared<Bytes>(Encode(Frame(3000, 3000, i))));
  messages.push_back(
      std::make_shared<Bytes>(Encode(StringMessage{"EMTrustStatus", 1.0, "status"})));
  messages.push_back(std::make_shared<Bytes>(Encode(StringMessage{"Image_Reference", 1.0, "own"})));
  for (const auto& message : messages) server.Broadcast(message);
  const std::vector<std::string> words = ReadAsWords(fd, 5);
  ::close(fd);
  return words;
}

TEST(IgtlServer, SmallMessagesGoAheadOfQueuedFramesAndAfterTheirOwnDevices) {
  const std::vector<std::string> words = SentToAClientThatReadsLate(64 * 1024);
  const std::vector<std::string> whileTheFirstWasSent = {"frame 1", "text status", "frame 2",
                                                         "frame 3", "text own"};
  const std::vector<std::string> beforeTheFirstWasBegun = {"text status", "frame 1", "frame 2",
                                                           "frame 3", "text own"};
  EXPECT_TRUE(words == whileTheFirstWasSent || words == beforeTheFirstWasBegun)
      << ::testing::PrintToString(words);
}

TEST(IgtlServer, WithoutSmallMessagesFirstItSendsInTheOrderBroadcast) {
  EXPECT_EQ(SentToAClientThatReadsLate(0),
            (std::vector<std::string>{"frame 1", "frame 2", "frame 3", "text status", "text own"}));
}

// A client that reads nothing fills its queue: frames are dropped before any status.
TEST(IgtlServer, AFullQueueDropsFramesBeforeSmallMessages) {
  IgtlServer server(AnyPort(4));
  server.Start();
  const int fd = RawConnect(server.port(), 4096);
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  const auto frame = std::make_shared<Bytes>(Encode(Frame(3000, 3000, 1)));
  for (int i = 1; i <= 6; ++i) server.Broadcast(frame);
  for (int i = 1; i <= 3; ++i)
    server.Broadcast(StringMessage{"EMTrustStatus", 1.0, std::to_string(i)});
  const std::uint64_t dropped = server.stats().droppedMessages;
  const std::vector<std::string> words = ReadAsWords(fd, 9 - dropped);
  ::close(fd);
  std::vector<std::string> texts;
  for (const std::string& word : words) {
    if (word.rfind("text", 0) == 0) texts.push_back(word);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"text 1", "text 2", "text 3"}));
  EXPECT_EQ(words.size() + dropped, 9u);
  EXPECT_GE(dropped, 2u);
}

TEST(IgtlServerClient, StalledVanishingAndGarbageClientsDoNotDisturbTheOthers) {
  IgtlServer server(AnyPort(16));
  server.Start();
  std::vector<std::unique_ptr<IgtlClient>> good;
  for (int c = 0; c < 3; ++c) {
    good.push_back(std::make_unique<IgtlClient>(ClientOf(server)));
    good.back()->Start();
  }
  const int stalled = RawConnect(server.port(), 4096);  // connects, never reads
  const int leavesMidMessage = RawConnect(server.port());
  const int sendsHalfAHeader = RawConnect(server.port());
  const int sendsGarbage = RawConnect(server.port());
  ASSERT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 7; }, kWait));

  const std::vector<std::uint8_t> garbage(100, 0xee);
  ASSERT_EQ(::send(sendsGarbage, garbage.data(), garbage.size(), 0), 100);
  ASSERT_EQ(::send(sendsHalfAHeader, garbage.data(), 29, 0), 29);
  ::close(sendsHalfAHeader);
  for (int i = 0; i < 300; ++i) {
    server.Broadcast(Frame(320, 240, i));
    if (i == 3) {
      std::uint8_t part[1000];
      ASSERT_GT(::recv(leavesMidMessage, part, sizeof part, 0), 0);
      ::close(leavesMidMessage);  // with unread data: the server's next send fails
    }
    // Paced by the good clients, so their queues never overflow and the stalled one's must.
    for (auto& client : good) {
      auto message = client->Pop(kWait);
      ASSERT_TRUE(message.has_value()) << "frame " << i;
      ASSERT_EQ(std::get<ImageMessage>(*message).pixels[0], static_cast<uint8_t>(i));
    }
  }
  const IgtlServerStats stats = server.stats();
  EXPECT_GT(stats.droppedMessages, 0u) << "the stalled client's queue should have overflowed";
  EXPECT_GE(stats.rejectedInputs, 1u);
  EXPECT_TRUE(server.WaitFor([](const auto& s) { return s.connectedClients == 4; }, kWait))
      << server.stats().connectedClients << " still connected";
  for (auto& client : good) EXPECT_EQ(client->stats().droppedMessages, 0u);
  ::close(stalled);
  ::close(sendsGarbage);
  server.Stop();
}

TEST(IgtlServerClient, ClientReconnectsAfterTheServerRestarts) {
  auto server = std::make_unique<IgtlServer>(AnyPort(64));
  server->Start();
  const std::uint16_t port = server->port();
  IgtlClientOptions options = ClientOf(*server);
  options.maxRetryDelay = milliseconds(200);
  IgtlClient client(options);
  client.Start();
  ASSERT_TRUE(server->WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  server->Broadcast(Numbered(1));
  ASSERT_TRUE(client.Pop(kWait).has_value());

  server->Stop();
  server.reset();
  IgtlServerOptions again = AnyPort(64);
  again.port = port;
  IgtlServer restarted(again);
  restarted.Start();
  ASSERT_TRUE(restarted.WaitFor([](const auto& s) { return s.connectedClients == 1; }, kWait));
  restarted.Broadcast(Numbered(2));
  auto message = client.Pop(kWait);
  ASSERT_TRUE(message.has_value());
  EXPECT_NEAR(std::get<TransformMessage>(*message).transform.translation().x(), 2.0, 1e-6);
  // At least one reconnection; more when a connect lands in the old listener's backlog just
  // before it closes (the kernel accepts it, the stopped server never does), which is then
  // seen to close and retried: that race is the client working as designed.
  EXPECT_GE(client.stats().connections, 2u);
}

TEST(IgtlServerClient, StopIsCleanWithClientsConnectedAndClientStopsWithoutServer) {
  IgtlServer server(AnyPort(8));
  server.Start();
  IgtlClient client(ClientOf(server));
  client.Start();
  ASSERT_TRUE(client.WaitConnected(kWait));
  server.Stop();
  server.Stop();
  client.Stop();
  EXPECT_FALSE(client.stats().connected);
}

TEST(IgtlServerClient, BindingAnAddressInUseFailsWithTheAddress) {
  IgtlServer first(AnyPort(8));
  first.Start();
  IgtlServerOptions same = AnyPort(8);
  same.port = first.port();
  IgtlServer second(same);
  try {
    second.Start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace emtrust
