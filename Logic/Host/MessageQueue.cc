#include "Host/MessageQueue.h"

namespace emtrust {

bool MessageQueue::Push(Message message) {
  bool kept = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() >= capacity_) {
      queue_.pop_front();
      ++dropped_;
      kept = false;
    }
    queue_.push_back(std::move(message));
  }
  pushed_.notify_one();
  return kept;
}

std::optional<Message> MessageQueue::PushReplacing(Message message) {
  std::optional<Message> replaced;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Message& queued : queue_) {
      if (DeviceName(queued) != DeviceName(message)) continue;
      replaced = std::move(queued);
      queued = std::move(message);
      break;
    }
  }
  if (replaced) return replaced;
  Push(std::move(message));
  return std::nullopt;
}

std::optional<Message> MessageQueue::Pop(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  pushed_.wait_for(lock, timeout, [this] { return !queue_.empty() || interrupted_; });
  interrupted_ = false;
  if (queue_.empty()) return std::nullopt;
  Message message = std::move(queue_.front());
  queue_.pop_front();
  return message;
}

std::size_t MessageQueue::PopAll(std::vector<Message>* out, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  pushed_.wait_for(lock, timeout, [this] { return !queue_.empty() || interrupted_; });
  interrupted_ = false;
  const std::size_t count = queue_.size();
  for (Message& message : queue_) out->push_back(std::move(message));
  queue_.clear();
  return count;
}

void MessageQueue::Interrupt() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  pushed_.notify_all();
}

std::uint64_t MessageQueue::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace emtrust
