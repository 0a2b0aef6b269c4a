#include "IGTL/IgtlClient.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>

#include "IGTL/MessageFramer.h"
#include "IGTL/Socket.h"

namespace emtrust {

namespace {
constexpr int kPollInterval_ms = 50;  // how quickly the receive thread notices Stop()
}

IgtlClient::IgtlClient(IgtlClientOptions options) : options_(std::move(options)) {}

IgtlClient::~IgtlClient() { Stop(); }

void IgtlClient::Start() {
  if (thread_.joinable()) return;
  stopping_ = false;
  thread_ = std::thread([this] { Run(); });
}

void IgtlClient::Stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void IgtlClient::Run() {
  auto delay = options_.firstRetryDelay;
  while (!stopping_) {
    std::string error;
    Socket socket = Socket::Connect(options_.host, options_.port, options_.connectTimeout, &error);
    if (socket.valid()) {
      delay = options_.firstRetryDelay;
      SetConnected(true);
      ReadUntilClosed(socket.fd());
      SetConnected(false);
      continue;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    stats_.lastError = error;
    changed_.wait_for(lock, delay, [this] { return stopping_.load(); });
    delay = std::min(delay * 2, options_.maxRetryDelay);
  }
}

void IgtlClient::SetConnected(bool connected) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.connected = connected;
    if (connected) ++stats_.connections;
  }
  changed_.notify_all();
}

void IgtlClient::ReadUntilClosed(int fd) {
  MessageFramer framer(options_.limits);
  std::uint8_t buffer[65536];
  while (!stopping_ && !framer.Broken()) {
    pollfd entry{fd, POLLIN, 0};
    if (::poll(&entry, 1, kPollInterval_ms) <= 0) continue;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) return;  // the server closed
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      return;
    }
    framer.Append(buffer, static_cast<std::size_t>(n));
    while (auto result = framer.Next()) Push(std::move(*result));
  }
}

void IgtlClient::Push(DecodeResult result) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!result.ok()) {
      ++stats_.decodeErrors;
      stats_.lastError = result.error().Describe();
      return;
    }
    if (queue_.size() >= options_.maxQueued) {
      queue_.pop_front();
      ++stats_.droppedMessages;
    }
    queue_.push_back(std::move(result.message()));
    ++stats_.receivedMessages;
  }
  changed_.notify_all();
}

std::optional<Message> IgtlClient::Pop(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, timeout, [this] { return !queue_.empty(); })) return std::nullopt;
  Message message = std::move(queue_.front());
  queue_.pop_front();
  return message;
}

IgtlClientStats IgtlClient::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool IgtlClient::WaitConnected(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [this] { return stats_.connected; });
}

}  // namespace emtrust
