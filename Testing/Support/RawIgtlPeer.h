#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "IGTL/MessageCodec.h"
#include "IGTL/Socket.h"

namespace emtrust {

// A loopback OpenIGTLink peer on a plain socket, for tests that send bytes built by hand (header
// v2, commands) and look at the bytes that come back, whole messages at a time.
class RawIgtlPeer {
 public:
  // Connects to 127.0.0.1:port; an invalid peer (valid() false) when that fails.
  static RawIgtlPeer Connect(std::uint16_t port);
  explicit RawIgtlPeer(Socket socket) : socket_(std::move(socket)) {}

  bool valid() const { return socket_.valid(); }
  // Sends all of `bytes`; false when the connection broke.
  bool Send(const Bytes& bytes);
  // The next whole message (header and body) as it arrived, or nothing within `timeout`.
  std::optional<Bytes> NextMessage(std::chrono::milliseconds timeout);
  // Decodes what arrives until a message satisfies `match` (others are dropped); its bytes, or
  // nothing within `timeout`.
  std::optional<Bytes> NextMatching(const std::function<bool(const Message&)>& match,
                                    std::chrono::milliseconds timeout);

 private:
  Socket socket_;
  Bytes received_;
};

// A one-client loopback server on a plain socket: the upstream that sends by hand.
class RawIgtlListener {
 public:
  RawIgtlListener();  // listens on a free port
  std::uint16_t port() const { return port_; }
  // The next client, or an invalid peer within `timeout`.
  RawIgtlPeer Accept(std::chrono::milliseconds timeout);

 private:
  Socket listener_;
  std::uint16_t port_ = 0;
};

}  // namespace emtrust
