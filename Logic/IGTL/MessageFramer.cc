#include "IGTL/MessageFramer.h"

namespace emtrust {

void MessageFramer::Append(const std::uint8_t* data, std::size_t size) {
  if (broken_) return;
  // Compact lazily so that many small messages cost one move, not one each.
  if (start_ > 0 && start_ * 2 >= buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

std::optional<DecodeResult> MessageFramer::Next() {
  if (broken_ || PendingBytes() < kIgtlHeaderSize) return std::nullopt;
  const std::uint8_t* begin = buffer_.data() + start_;
  auto header = DecodeHeader(begin, limits_);
  if (auto* error = std::get_if<DecodeError>(&header)) {
    broken_ = true;
    return DecodeResult(*error);
  }
  const std::uint64_t bodyBytes = std::get<MessageHeaderInfo>(header).bodyBytes;
  if (PendingBytes() - kIgtlHeaderSize < bodyBytes) return std::nullopt;
  const std::size_t total = kIgtlHeaderSize + static_cast<std::size_t>(bodyBytes);
  DecodeResult result = Decode(begin, total, limits_);
  start_ += total;
  return result;
}

}  // namespace emtrust
