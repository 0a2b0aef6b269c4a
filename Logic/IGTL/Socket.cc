#include "IGTL/Socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace emtrust {

Socket& Socket::operator=(Socket&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.Release();
  }
  return *this;
}

int Socket::Release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Socket::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void MakeNonBlocking(int fd) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK);
  int on = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
}

Socket Socket::Listen(const std::string& address, std::uint16_t port) {
  const std::string where = "IGTL server " + address + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1) {
    throw std::runtime_error(where + ": address: expected an IPv4 address");
  }
  Socket socket(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!socket.valid()) throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  // A restarted server must get its port back while old connections sit in TIME_WAIT.
  int on = 1;
  ::setsockopt(socket.fd(), SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  if (::bind(socket.fd(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(socket.fd(), 64) != 0) {
    throw std::runtime_error(where + ": " + std::strerror(errno));
  }
  MakeNonBlocking(socket.fd());
  return socket;
}

namespace {

// Waits for a non-blocking connect() to finish; the empty string on success.
std::string FinishConnect(int fd, std::chrono::milliseconds timeout) {
  pollfd entry{fd, POLLOUT, 0};
  const int ready = ::poll(&entry, 1, static_cast<int>(timeout.count()));
  if (ready == 0) return "connect timed out";
  if (ready < 0) return std::strerror(errno);
  int error = 0;
  socklen_t length = sizeof error;
  ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
  return error == 0 ? std::string() : std::string(std::strerror(error));
}

}  // namespace

Socket Socket::Connect(const std::string& host, std::uint16_t port,
                       std::chrono::milliseconds timeout, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int status = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
      status != 0) {
    *error = host + ": " + ::gai_strerror(status);
    return Socket();
  }
  Socket socket(::socket(found->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (socket.valid()) {
    MakeNonBlocking(socket.fd());
    const int status = ::connect(socket.fd(), found->ai_addr, found->ai_addrlen);
    *error = status == 0            ? std::string()
             : errno == EINPROGRESS ? FinishConnect(socket.fd(), timeout)
                                    : std::string(std::strerror(errno));
  } else {
    *error = std::strerror(errno);
  }
  ::freeaddrinfo(found);
  if (!error->empty()) {
    *error = host + ":" + service + ": " + *error;
    return Socket();
  }
  return socket;
}

std::uint16_t Socket::LocalPort() const {
  sockaddr_in addr{};
  socklen_t length = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &length);
  return ntohs(addr.sin_port);
}

}  // namespace emtrust
