// Device-server throughput: one replayed frame's messages (three TRANSFORMs and an 820x616
// B-scan, as PLUS's N-wire set sends them) broadcast to 10 loopback clients, in messages/s and
// bytes/s delivered to all of them. Baseline, measured in the same run: the same to one client.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"

namespace emtrust {
namespace {

std::vector<std::shared_ptr<const Bytes>> FrameMessages() {
  std::vector<std::shared_ptr<const Bytes>> encoded;
  for (const char* name : {"ProbeToTracker", "ReferenceToTracker", "ProbeToReference"}) {
    TransformMessage pose;
    pose.deviceName = name;
    encoded.push_back(std::make_shared<const Bytes>(Encode(pose)));
  }
  ImageMessage image;
  image.deviceName = "Image_Reference";
  image.width = 820;
  image.height = 616;
  image.spacing_mm = Eigen::Vector3d::Constant(0.08);
  image.pixels.assign(820 * 616, 128);
  encoded.push_back(std::make_shared<const Bytes>(Encode(image)));
  return encoded;
}

void BM_BroadcastToClients(benchmark::State& state) {
  const auto clientCount = static_cast<std::size_t>(state.range(0));
  IgtlServerOptions options;
  options.port = 0;
  options.maxQueuedPerClient = 1 << 20;  // nothing dropped: every message is delivered
  IgtlServer server(options);
  server.Start();
  std::vector<std::unique_ptr<IgtlClient>> clients;
  for (std::size_t c = 0; c < clientCount; ++c) {
    IgtlClientOptions clientOptions;
    clientOptions.port = server.port();
    clientOptions.maxQueued = 1 << 20;
    clients.push_back(std::make_unique<IgtlClient>(clientOptions));
    clients.back()->Start();
    clients.back()->WaitConnected(std::chrono::seconds(5));
  }
  const auto frame = FrameMessages();
  std::size_t frameBytes = 0;
  for (const auto& m : frame) frameBytes += m->size();
  std::uint64_t expected = 0;
  for (auto _ : state) {
    for (const auto& m : frame) server.Broadcast(m);
    expected += frame.size();
    // Delivered means decoded by every client, drained as it arrives.
    for (auto& client : clients) {
      while (client->stats().receivedMessages < expected) client->Pop(std::chrono::milliseconds(1));
    }
  }
  const double deliveries = double(state.iterations()) * double(clientCount);
  state.counters["messages_per_s"] =
      benchmark::Counter(deliveries * frame.size(), benchmark::Counter::kIsRate);
  state.counters["bytes_per_s"] =
      benchmark::Counter(deliveries * frameBytes, benchmark::Counter::kIsRate);
  for (auto& client : clients) client->Stop();
  server.Stop();
}
BENCHMARK(BM_BroadcastToClients)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
