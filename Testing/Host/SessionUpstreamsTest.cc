// The session fed by a device set's servers as the project's device sets serve it — the tracking
// on one port, the laparoscope's video on another — and serving the Overlay on a port of its
// own; and, where one upstream carries both, the tracking never waiting for a frame's
// processing. Real sockets on loopback.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"
#include "Pipeline/OnlineRig.h"

namespace emtrust {
namespace {

constexpr std::chrono::seconds kWait{30};

IgtlServerOptions LoopbackAnyPort() {
  IgtlServerOptions options;
  options.port = 0;
  options.smallMessageBytes = 0;  // first in first out, as PlusServer sends
  options.limits.maxBodyBytes = 64u << 20;
  return options;
}

// A device server on loopback sending, until stopped, the rig's tracking every 4 ms and/or its
// video every 40 ms, stamped with the host's clock.
class RigServer {
 public:
  RigServer(const testing::OnlineRig& rig, bool tracking, bool video) : server_(LoopbackAnyPort()) {
    server_.Start();
    thread_ = std::thread([this, &rig, tracking, video] {
      const HostClock clock;
      for (int i = 0; !stop_; ++i) {
        if (tracking) {
          for (Message& m : rig.TrackingSample(i * 0.004)) {
            std::get<TransformMessage>(m).timestamp_s = clock.Now();
            server_.Broadcast(m);
          }
        }
        if (video && i % 10 == 0) server_.Broadcast(rig.VideoFrame(clock.Now(), 360, 288));
        std::this_thread::sleep_for(std::chrono::milliseconds(4));
      }
    });
  }
  ~RigServer() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    server_.Stop();
  }
  std::uint16_t port() const { return server_.port(); }
  IgtlServer& server() { return server_; }

 private:
  IgtlServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

IgtlClientOptions ClientOf(std::uint16_t port) {
  IgtlClientOptions options;
  options.port = port;
  options.maxQueued = 1 << 16;
  options.limits.maxBodyBytes = 64u << 20;
  return options;
}

// The messages of each device name a client gets until `enough` holds or the bound passes.
template <class Enough>
std::map<std::string, int> Receive(IgtlClient& client, Enough enough) {
  std::map<std::string, int> received;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (!enough(received) && std::chrono::steady_clock::now() < deadline) {
    if (const auto m = client.Pop(std::chrono::milliseconds(50))) ++received[DeviceName(*m)];
  }
  return received;
}

// The latest EMTrustStatus's "State" a client gets within a bound after `count` statuses.
std::string StateAfter(IgtlClient& client, int count) {
  std::string state;
  int seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (seen < count && std::chrono::steady_clock::now() < deadline) {
    const auto m = client.Pop(std::chrono::milliseconds(50));
    const auto* text = m ? std::get_if<StringMessage>(&*m) : nullptr;
    if (text == nullptr || text->deviceName != kStatusDeviceName) continue;
    ++seen;
    const std::size_t at = text->text.find("\"State\": \"");
    state = at == std::string::npos
                ? ""
                : text->text.substr(at + 10, text->text.find('"', at + 10) - at - 10);
  }
  return state;
}

TEST(SessionUpstreams, TheDeviceSetsServersAreMergedAndTheOverlayServedApart) {
  testing::OnlineRig rig;
  RigServer tracking(rig, true, false);
  RigServer video(rig, false, true);
  OnlineSession session(testing::RigCalibrationFile(rig, true), nullptr);
  session.Listen(0, "127.0.0.1", 0);
  const SessionStatus listening = session.status();
  ASSERT_NE(listening.videoListenPort, 0);
  ASSERT_NE(listening.videoListenPort, listening.listenPort);
  IgtlClient results(ClientOf(listening.listenPort));
  IgtlClient overlay(ClientOf(listening.videoListenPort));
  results.Start();
  overlay.Start();
  ASSERT_TRUE(results.WaitConnected(kWait) && overlay.WaitConnected(kWait));
  UpstreamSpec spec;
  spec.port = tracking.port();
  spec.moreServers.push_back({"127.0.0.1", video.port()});
  session.Connect(spec);

  const auto onResults = Receive(results, [](const std::map<std::string, int>& r) {
    return r.count(kStatusDeviceName) && r.at(kStatusDeviceName) > 100 && r.count("ShaftToTracker");
  });
  std::string names;
  for (const auto& [name, count] : onResults) names += name + " " + std::to_string(count) + "; ";
  EXPECT_GT(onResults.count("ShaftToTracker"), 0u) << names;
  EXPECT_EQ(onResults.count(outputs::kOverlay), 0u) << "the Overlay has a port of its own";
  const auto onVideo = Receive(overlay, [](const std::map<std::string, int>& r) {
    return r.count(outputs::kOverlay) && r.at(outputs::kOverlay) >= 5;
  });
  EXPECT_GE(onVideo.count(outputs::kOverlay) ? onVideo.at(outputs::kOverlay) : 0, 5);
  EXPECT_EQ(onVideo.size(), 1u) << "nothing but the Overlay on its port";
  const SessionStatus status = session.status();
  EXPECT_EQ(status.upstream, LinkState::kConnected);
  EXPECT_EQ(status.upstreamDescription, "127.0.0.1:" + std::to_string(tracking.port()) +
                                            " + 127.0.0.1:" + std::to_string(video.port()));
  EXPECT_EQ(StateAfter(results, 20), "OK");

  // Each stream goes stale on its own: without the video the tracking goes on as it was...
  video.Stop();
  EXPECT_EQ(StateAfter(results, 200), "OK");
  EXPECT_EQ(session.status().upstream, LinkState::kConnecting) << "one server is gone";
  // ...and without the tracking the state is UNKNOWN.
  tracking.Stop();
  EXPECT_EQ(StateAfter(results, 5), "UNKNOWN");
  results.Stop();
  overlay.Stop();
}

// One upstream carrying both: a 4K frame, whose overlay takes tens of milliseconds to draw, then
// tracking samples right behind it. Their statuses come out before the frame's Overlay: the
// tracking did not wait for the frame's processing.
TEST(SessionUpstreams, ATransformBehindAFrameDoesNotWaitForItsProcessing) {
  testing::OnlineRig rig;
  IgtlServer upstream(LoopbackAnyPort());
  upstream.Start();
  OnlineSession session(testing::RigCalibrationFile(rig, true), nullptr);
  session.Listen(0);
  IgtlClient client(ClientOf(session.status().listenPort));
  client.Start();
  ASSERT_TRUE(client.WaitConnected(kWait));
  UpstreamSpec spec;
  spec.port = upstream.port();
  session.Connect(spec);
  ASSERT_TRUE(
      upstream.WaitFor([](const IgtlServerStats& s) { return s.connectedClients == 1; }, kWait));
  const HostClock clock;
  const double start_s = clock.Now();
  double stamp_s = start_s;
  std::set<long long> sent_us;  // OpenIGTLink stamps keep microseconds
  auto sendTracking = [&](int samples) {
    for (int i = 0; i < samples; ++i) {
      stamp_s += 0.004;
      sent_us.insert(std::llround(stamp_s * 1e6));
      for (Message& m : rig.TrackingSample(stamp_s - start_s)) {
        std::get<TransformMessage>(m).timestamp_s = stamp_s;
        upstream.Broadcast(m);
      }
    }
  };
  sendTracking(50);  // the pipeline has its poses
  ASSERT_NE(StateAfter(client, 30), "") << "no statuses";
  const double frame_s = stamp_s + 0.001;
  upstream.Broadcast(rig.VideoFrame(frame_s, 3840, 2160));
  sent_us.clear();
  sendTracking(10);
  int statusesBefore = 0;
  bool overlay = false;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (!overlay && std::chrono::steady_clock::now() < deadline) {
    const auto m = client.Pop(std::chrono::milliseconds(50));
    if (!m) continue;
    if (const auto* image = std::get_if<ImageMessage>(&*m)) {
      overlay =
          image->deviceName == outputs::kOverlay && std::abs(image->timestamp_s - frame_s) < 1e-6;
    } else if (const auto* text = std::get_if<StringMessage>(&*m)) {
      if (text->deviceName == kStatusDeviceName &&
          sent_us.count(std::llround(text->timestamp_s * 1e6))) {
        ++statusesBefore;
      }
    }
  }
  ASSERT_TRUE(overlay) << "the frame's Overlay never came";
  EXPECT_EQ(statusesBefore, 10) << "statuses of the samples behind the frame, before its Overlay";
  client.Stop();
  upstream.Stop();
}

}  // namespace
}  // namespace emtrust
