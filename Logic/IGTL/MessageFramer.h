#pragma once

#include <cstddef>
#include <optional>

#include "IGTL/MessageCodec.h"

namespace emtrust {

// Cuts a byte stream (as a socket delivers it, in any chunking) into messages and decodes them.
// After a result that is not Skippable() the stream has lost its framing: Broken() turns true
// and the connection should be closed.
class MessageFramer {
 public:
  explicit MessageFramer(DecodeLimits limits = {}) : limits_(limits) {}

  void Append(const std::uint8_t* data, std::size_t size);
  // The next decoded message or error, or nothing until more bytes arrive.
  std::optional<DecodeResult> Next();
  bool Broken() const { return broken_; }
  // Bytes of a message begun but not yet complete (a peer that stops mid-message leaves some).
  std::size_t PendingBytes() const { return buffer_.size() - start_; }

 private:
  DecodeLimits limits_;
  Bytes buffer_;
  std::size_t start_ = 0;
  bool broken_ = false;
};

}  // namespace emtrust
