#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <variant>

#include "IGTL/BufferPool.h"
#include "IGTL/MessageCodec.h"

namespace emtrust {

// A large message cut from the stream, undecoded: its header and body, whole.
using UndecodedMessage = std::shared_ptr<const Bytes>;

// Cuts a byte stream (as a socket delivers it, in any chunking) into messages and decodes them.
// After a result that is not Skippable() the stream has lost its framing: Broken() turns true
// and the connection should be closed.
//
// Bytes go in by Append(), or are received straight into the framer (ReceiveBuffer(), then
// Commit()): a message of at least `ownBufferBytes` (header and body) then gets a buffer of its
// own from `pool`, its body is received into that, and NextFramed() hands it over undecoded, so
// that a frame of megabytes is neither copied nor decoded on the receiving thread.
class MessageFramer {
 public:
  explicit MessageFramer(DecodeLimits limits = {},
                         std::size_t ownBufferBytes = std::numeric_limits<std::size_t>::max(),
                         std::shared_ptr<BufferPool> pool = nullptr);

  void Append(const std::uint8_t* data, std::size_t size);
  // Where the next bytes received go, with room for `*room` of them; then Commit(received).
  std::uint8_t* ReceiveBuffer(std::size_t* room);
  void Commit(std::size_t received);

  // The next message, decoded (or the error), or nothing until more bytes arrive.
  std::optional<DecodeResult> Next();
  // As Next(), but a message of at least ownBufferBytes comes undecoded.
  std::optional<std::variant<DecodeResult, UndecodedMessage>> NextFramed();

  bool Broken() const { return broken_; }
  // Bytes of a message begun but not yet complete (a peer that stops mid-message leaves some).
  std::size_t PendingBytes() const;

 private:
  bool ReceivingLarge() const { return large_ && largeFilled_ < large_->size(); }
  void MakeRoom();

  DecodeLimits limits_;
  std::size_t ownBufferBytes_;
  std::shared_ptr<BufferPool> pool_;
  Bytes buffer_;  // bytes [start_, end_) are received and not yet cut
  std::size_t start_ = 0;
  std::size_t end_ = 0;
  std::shared_ptr<Bytes> large_;  // a large message, received up to largeFilled_
  std::size_t largeFilled_ = 0;
  bool broken_ = false;
};

}  // namespace emtrust
