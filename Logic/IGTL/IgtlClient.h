#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <variant>

#include "IGTL/MessageCodec.h"
#include "IGTL/MessageFramer.h"

namespace emtrust {

struct IgtlClientOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultIgtlPort;
  std::size_t maxQueued = 1024;  // decoded messages; beyond it the oldest is dropped
  // Messages from this size on (header and body: a B-scan, a video frame) are decoded on a thread
  // of their own, so that the small ones behind them in the stream are queued at once.
  // Messages waiting for that thread are bounded by maxQueued as well.
  std::size_t decodeAsideBytes = 64 * 1024;
  DecodeLimits limits;
  std::chrono::milliseconds connectTimeout{1000};
  std::chrono::milliseconds firstRetryDelay{50};  // doubles after each failed attempt...
  std::chrono::milliseconds maxRetryDelay{2000};  // ...up to this
  // Called after each message is queued, on the client's threads and outside its locks (one
  // consumer of several clients waits on all of them): it must be quick and must not block.
  std::function<void()> onQueued;
};

struct IgtlClientStats {
  bool connected = false;
  std::uint64_t connections = 0;       // successful connects, first one included
  std::uint64_t receivedMessages = 0;  // decoded and queued
  std::uint64_t droppedMessages = 0;   // pushed out of a full queue
  std::uint64_t decodeErrors = 0;
  std::string lastError;  // the latest decode or connection error, as Describe() words it
};

// An OpenIGTLink client (as Slicer's OpenIGTLinkIF connects to PlusServer). Its receive thread
// cuts the stream into messages and decodes the small ones into a bounded queue that the host's
// thread drains; large ones (decodeAsideBytes) are received into buffers of their own and
// decoded, CRC included, on a second thread. When the server goes away it reconnects with
// exponential backoff until stopped.
//
// Order: the messages of one device (one device name) are popped in the order they were sent,
// whatever their sizes. Across devices a small message may overtake a large one sent before it:
// a TRANSFORM right behind a 6 MB IMAGE is popped while that image is still being checked.
class IgtlClient {
 public:
  explicit IgtlClient(IgtlClientOptions options);
  ~IgtlClient();
  IgtlClient(const IgtlClient&) = delete;
  IgtlClient& operator=(const IgtlClient&) = delete;

  void Start();
  // Stops within about one poll interval (50 ms) plus a connect timeout; idempotent.
  void Stop();

  // The oldest queued message, waiting at most `timeout` for one.
  std::optional<Message> Pop(std::chrono::milliseconds timeout = std::chrono::milliseconds(0));
  IgtlClientStats stats() const;
  bool WaitConnected(std::chrono::milliseconds timeout) const;

 private:
  using Framed = std::variant<DecodeResult, UndecodedMessage>;
  // A message for the second thread: a large one to decode, or one of a device that has a large
  // one there (to follow it).
  struct Aside {
    std::string deviceName;
    Framed framed;
  };

  void Run();
  void ReadUntilClosed(int fd);
  void Route(Framed framed);
  void PutAside(Aside aside);
  void DecodeAside();
  void Push(DecodeResult result);
  void SetConnected(bool connected);

  IgtlClientOptions options_;
  std::shared_ptr<BufferPool> largeBuffers_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<Message> queue_;
  IgtlClientStats stats_;

  std::thread decoder_;
  std::mutex asideMutex_;  // never held with mutex_
  std::condition_variable asideChanged_;
  std::deque<Aside> aside_;
  // Messages per device in aside_ or being decoded; only the receive thread adds to it.
  std::unordered_map<std::string, int> asideOfDevice_;
};

}  // namespace emtrust
