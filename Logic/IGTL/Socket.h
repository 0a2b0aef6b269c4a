#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace emtrust {

// A POSIX TCP socket descriptor that closes itself. The server and client use plain POSIX
// sockets rather than igtl::ServerSocket/ClientSocket: those block in send() and receive()
// without a bound, so one stalled peer would stall every other, and they offer no poll() over
// many peers. The OpenIGTLink library is still what packs and unpacks every message.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket() { Close(); }
  Socket(Socket&& other) noexcept : fd_(other.Release()) {}
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int Release();
  void Close();

  // A non-blocking socket listening on address:port (port 0: the system picks a free one).
  // Throws std::runtime_error naming the address and the system's reason.
  static Socket Listen(const std::string& address, std::uint16_t port);
  // A non-blocking socket connected to host:port within `timeout`, or an invalid one with the
  // reason in `*error`.
  static Socket Connect(const std::string& host, std::uint16_t port,
                        std::chrono::milliseconds timeout, std::string* error);

  std::uint16_t LocalPort() const;

 private:
  int fd_ = -1;
};

// Sets O_NONBLOCK (and TCP_NODELAY, so small TRANSFORMs leave at once).
void MakeNonBlocking(int fd);

}  // namespace emtrust
