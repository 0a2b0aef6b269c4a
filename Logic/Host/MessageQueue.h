#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

#include "IGTL/Messages.h"

namespace emtrust {

// A bounded queue of messages between two threads: the newest are kept when it is full (the
// oldest is dropped and counted), and a reader waits a bounded time for the next.
class MessageQueue {
 public:
  explicit MessageQueue(std::size_t capacity) : capacity_(capacity) {}

  // Returns false when it dropped the oldest message to make room.
  bool Push(Message message);
  // Latest value per device: a queued message of the same device name is replaced by `message`
  // and handed back (not counted as dropped); otherwise as Push.
  std::optional<Message> PushReplacing(Message message);
  std::optional<Message> Pop(std::chrono::milliseconds timeout);
  // Moves every queued message to the end of `out`, waiting up to `timeout` for the first;
  // returns how many it moved.
  std::size_t PopAll(std::vector<Message>* out, std::chrono::milliseconds timeout);
  // Wakes a waiting reader at once (for stopping).
  void Interrupt();
  std::uint64_t dropped() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable pushed_;
  std::deque<Message> queue_;
  std::uint64_t dropped_ = 0;
  bool interrupted_ = false;
};

}  // namespace emtrust
