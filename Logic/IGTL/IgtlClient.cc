#include "IGTL/IgtlClient.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>

#include "IGTL/Socket.h"

namespace emtrust {

namespace {
constexpr int kPollInterval_ms = 50;  // how quickly the receive thread notices Stop()
}

IgtlClient::IgtlClient(IgtlClientOptions options)
    : options_(std::move(options)), largeBuffers_(BufferPool::Create(4)) {}

IgtlClient::~IgtlClient() { Stop(); }

void IgtlClient::Start() {
  if (thread_.joinable()) return;
  stopping_ = false;
  decoder_ = std::thread([this] { DecodeAside(); });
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
  {
    // Taken once so that the decoder is either waiting (and woken) or sees stopping_.
    std::lock_guard<std::mutex> lock(asideMutex_);
  }
  asideChanged_.notify_all();
  decoder_.join();
  aside_.clear();
  asideOfDevice_.clear();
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

// Received straight into the framer: a large message's body into its own buffer, which goes to
// the decoder as it is.
void IgtlClient::ReadUntilClosed(int fd) {
  MessageFramer framer(options_.limits, options_.decodeAsideBytes, largeBuffers_);
  while (!stopping_ && !framer.Broken()) {
    pollfd entry{fd, POLLIN, 0};
    if (::poll(&entry, 1, kPollInterval_ms) <= 0) continue;
    std::size_t room = 0;
    std::uint8_t* into = framer.ReceiveBuffer(&room);
    const ssize_t n = ::recv(fd, into, room, MSG_DONTWAIT);
    if (n == 0) return;  // the server closed
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      return;
    }
    framer.Commit(static_cast<std::size_t>(n));
    while (auto framed = framer.NextFramed()) Route(std::move(*framed));
  }
}

// Small messages to the queue at once, unless their device has a message with the decoder;
// large ones to the decoder. Errors are counted at once: they have no order to keep.
void IgtlClient::Route(Framed framed) {
  if (auto* undecoded = std::get_if<UndecodedMessage>(&framed)) {
    auto header = DecodeHeader((*undecoded)->data(), options_.limits);  // the framer checked it
    std::string deviceName = std::get<MessageHeaderInfo>(std::move(header)).deviceName;
    PutAside({std::move(deviceName), std::move(framed)});
    return;
  }
  DecodeResult& result = std::get<DecodeResult>(framed);
  bool follows = false;
  if (result.ok()) {
    std::lock_guard<std::mutex> lock(asideMutex_);
    follows = asideOfDevice_.count(DeviceName(result.message())) != 0;
  }
  if (!follows) {
    Push(std::move(result));
    return;
  }
  std::string deviceName = DeviceName(result.message());
  PutAside({std::move(deviceName), std::move(framed)});
}

void IgtlClient::PutAside(Aside aside) {
  bool dropped = false;
  {
    std::lock_guard<std::mutex> lock(asideMutex_);
    if (aside_.size() >= options_.maxQueued) {
      auto oldest = asideOfDevice_.find(aside_.front().deviceName);
      if (--oldest->second == 0) asideOfDevice_.erase(oldest);
      aside_.pop_front();
      dropped = true;
    }
    ++asideOfDevice_[aside.deviceName];
    aside_.push_back(std::move(aside));
  }
  asideChanged_.notify_one();
  if (!dropped) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.droppedMessages;
}

// The decoder thread: each message in turn to the queue, decoded here when it came undecoded.
// Its device's count drops only once it is queued, so that a later message of the device that
// the receive thread queues directly comes after it.
void IgtlClient::DecodeAside() {
  while (true) {
    std::optional<Aside> next;
    {
      std::unique_lock<std::mutex> lock(asideMutex_);
      asideChanged_.wait(lock, [this] { return stopping_ || !aside_.empty(); });
      if (stopping_) return;
      next.emplace(std::move(aside_.front()));
      aside_.pop_front();
    }
    if (auto* undecoded = std::get_if<UndecodedMessage>(&next->framed)) {
      DecodeResult result = Decode(**undecoded, options_.limits);
      undecoded->reset();  // the buffer back to the pool for the next frame
      Push(std::move(result));
    } else {
      Push(std::get<DecodeResult>(std::move(next->framed)));
    }
    std::lock_guard<std::mutex> lock(asideMutex_);
    auto count = asideOfDevice_.find(next->deviceName);
    if (count != asideOfDevice_.end() && --count->second == 0) asideOfDevice_.erase(count);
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
  if (options_.onQueued) options_.onQueued();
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
