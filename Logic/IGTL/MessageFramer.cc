#include "IGTL/MessageFramer.h"

#include <algorithm>
#include <cstring>

namespace emtrust {

namespace {
// What one receive may bring at least: the socket is read in chunks of this.
constexpr std::size_t kReceiveChunk = 64 * 1024;
}  // namespace

MessageFramer::MessageFramer(DecodeLimits limits, std::size_t ownBufferBytes,
                             std::shared_ptr<BufferPool> pool)
    : limits_(limits), ownBufferBytes_(ownBufferBytes), pool_(std::move(pool)) {}

std::size_t MessageFramer::PendingBytes() const {
  return (end_ - start_) + (ReceivingLarge() ? largeFilled_ : 0);
}

void MessageFramer::Append(const std::uint8_t* data, std::size_t size) {
  while (size > 0 && !broken_) {
    std::size_t room = 0;
    std::uint8_t* into = ReceiveBuffer(&room);
    const std::size_t n = std::min(room, size);
    std::memcpy(into, data, n);
    Commit(n);
    data += n;
    size -= n;
  }
}

std::uint8_t* MessageFramer::ReceiveBuffer(std::size_t* room) {
  if (ReceivingLarge()) {
    *room = large_->size() - largeFilled_;
    return large_->data() + largeFilled_;
  }
  MakeRoom();
  *room = buffer_.size() - end_;
  return buffer_.data() + end_;
}

// Moves what is left to the front once half the buffer is cut (many small messages cost one
// move, not one each), and grows it to a chunk's room beyond what it holds.
void MessageFramer::MakeRoom() {
  if (start_ == end_) {
    start_ = end_ = 0;
  } else if (start_ > 0 && start_ * 2 >= buffer_.size()) {
    std::memmove(buffer_.data(), buffer_.data() + start_, end_ - start_);
    end_ -= start_;
    start_ = 0;
  }
  if (buffer_.size() - end_ < kReceiveChunk) buffer_.resize(end_ + kReceiveChunk);
}

void MessageFramer::Commit(std::size_t received) {
  if (ReceivingLarge()) {
    largeFilled_ += received;
  } else {
    end_ += received;
  }
}

std::optional<DecodeResult> MessageFramer::Next() {
  auto framed = NextFramed();
  if (!framed) return std::nullopt;
  if (auto* undecoded = std::get_if<UndecodedMessage>(&*framed))
    return Decode(**undecoded, limits_);
  return std::get<DecodeResult>(std::move(*framed));
}

std::optional<std::variant<DecodeResult, UndecodedMessage>> MessageFramer::NextFramed() {
  if (broken_) return std::nullopt;
  if (large_) {
    if (ReceivingLarge()) return std::nullopt;
    largeFilled_ = 0;
    return UndecodedMessage(std::move(large_));
  }
  if (end_ - start_ < kIgtlHeaderSize) return std::nullopt;
  const std::uint8_t* begin = buffer_.data() + start_;
  auto header = DecodeHeader(begin, limits_);
  if (auto* error = std::get_if<DecodeError>(&header)) {
    broken_ = true;
    return DecodeResult(*error);
  }
  const std::size_t total =
      kIgtlHeaderSize + static_cast<std::size_t>(std::get<MessageHeaderInfo>(header).bodyBytes);
  if (total >= ownBufferBytes_) {
    // Its own buffer, with what has arrived of it; the rest is received straight into it.
    if (!pool_) pool_ = BufferPool::Create(2);
    large_ = pool_->TakeSized(total);
    largeFilled_ = std::min(total, end_ - start_);
    std::memcpy(large_->data(), begin, largeFilled_);
    start_ += largeFilled_;
    return NextFramed();
  }
  if (end_ - start_ < total) return std::nullopt;
  DecodeResult result = Decode(begin, total, limits_);
  start_ += total;
  return result;
}

}  // namespace emtrust
