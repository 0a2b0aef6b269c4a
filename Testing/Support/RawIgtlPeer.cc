#include "Support/RawIgtlPeer.h"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>

namespace emtrust {

namespace {
using Clock = std::chrono::steady_clock;

int RemainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() < 0 ? 0 : static_cast<int>(left.count());
}
}  // namespace

RawIgtlPeer RawIgtlPeer::Connect(std::uint16_t port) {
  std::string error;
  return RawIgtlPeer(Socket::Connect("127.0.0.1", port, std::chrono::milliseconds(5000), &error));
}

bool RawIgtlPeer::Send(const Bytes& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    pollfd entry{socket_.fd(), POLLOUT, 0};
    if (::poll(&entry, 1, 5000) <= 0) return false;
    const ssize_t n =
        ::send(socket_.fd(), bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return false;
    if (n > 0) sent += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<Bytes> RawIgtlPeer::NextMessage(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (received_.size() >= kIgtlHeaderSize) {
      const auto header = DecodeHeader(received_.data());
      if (const auto* info = std::get_if<MessageHeaderInfo>(&header)) {
        const std::size_t total = kIgtlHeaderSize + static_cast<std::size_t>(info->bodyBytes);
        if (received_.size() >= total) {
          Bytes message(received_.begin(), received_.begin() + static_cast<long>(total));
          received_.erase(received_.begin(), received_.begin() + static_cast<long>(total));
          return message;
        }
      } else {
        return std::nullopt;  // not a header: the peer's bug, which the test will report
      }
    }
    pollfd entry{socket_.fd(), POLLIN, 0};
    if (::poll(&entry, 1, RemainingMs(deadline)) <= 0) return std::nullopt;
    std::uint8_t buffer[65536];
    const ssize_t n = ::recv(socket_.fd(), buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) return std::nullopt;
    if (n > 0) received_.insert(received_.end(), buffer, buffer + n);
  }
}

std::optional<Bytes> RawIgtlPeer::NextMatching(const std::function<bool(const Message&)>& match,
                                               std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (std::optional<Bytes> message =
             NextMessage(std::chrono::milliseconds(RemainingMs(deadline)))) {
    const DecodeResult decoded = Decode(*message);
    if (decoded.ok() && match(decoded.message())) return message;
  }
  return std::nullopt;
}

RawIgtlListener::RawIgtlListener()
    : listener_(Socket::Listen("127.0.0.1", 0)), port_(listener_.LocalPort()) {}

RawIgtlPeer RawIgtlListener::Accept(std::chrono::milliseconds timeout) {
  pollfd entry{listener_.fd(), POLLIN, 0};
  if (::poll(&entry, 1, static_cast<int>(timeout.count())) <= 0) return RawIgtlPeer(Socket());
  Socket accepted(::accept4(listener_.fd(), nullptr, nullptr, SOCK_CLOEXEC));
  if (accepted.valid()) MakeNonBlocking(accepted.fd());
  return RawIgtlPeer(std::move(accepted));
}

}  // namespace emtrust
