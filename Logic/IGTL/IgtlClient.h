#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "IGTL/MessageCodec.h"

namespace emtrust {

struct IgtlClientOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultIgtlPort;
  std::size_t maxQueued = 1024;  // decoded messages; beyond it the oldest is dropped
  DecodeLimits limits;
  std::chrono::milliseconds connectTimeout{1000};
  std::chrono::milliseconds firstRetryDelay{50};  // doubles after each failed attempt...
  std::chrono::milliseconds maxRetryDelay{2000};  // ...up to this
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
// only decodes into a bounded queue that the host's thread drains; when the server goes away it
// reconnects with exponential backoff until stopped.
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
  void Run();
  void ReadUntilClosed(int fd);
  void Push(DecodeResult result);
  void SetConnected(bool connected);

  IgtlClientOptions options_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<Message> queue_;
  IgtlClientStats stats_;
};

}  // namespace emtrust
