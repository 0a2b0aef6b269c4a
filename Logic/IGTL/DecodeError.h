#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "IGTL/Messages.h"

namespace emtrust {

enum class DecodeErrorKind {
  kBadHeader,           // not an OpenIGTLink header: the stream cannot be trusted further
  kBodyTooLarge,        // the header announces more than the configured limit
  kTruncated,           // fewer bytes than the header announced
  kCrcMismatch,         // the body does not match the header's CRC
  kUnknownType,         // a device type this codec does not decode; body can be skipped
  kUnsupportedVersion,  // header version 3 or later, which no protocol defines yet
  kBadContent,          // framing fine, content invalid (NaN, non-rigid, size mismatch...)
};

// Why a message could not be decoded: which message (type and device name), which field, what
// was expected and what arrived. Values rather than exceptions, because a receive thread meets
// bad input routinely and must go on.
struct DecodeError {
  DecodeErrorKind kind = DecodeErrorKind::kBadContent;
  std::string deviceType;
  std::string deviceName;
  std::string field;
  std::string expected;
  std::string got;

  // "IGTL TRANSFORM 'ProbeToTracker': matrix: expected finite values, got NaN at (0, 3)"
  std::string Describe() const;
  // True when the stream is still framed after this message and the next one can be read.
  bool Skippable() const;
};

const char* ToString(DecodeErrorKind kind);

// Either a decoded message or the reason it was not decoded.
class DecodeResult {
 public:
  DecodeResult(Message message) : value_(std::move(message)) {}  // NOLINT: implicit by design
  DecodeResult(DecodeError error) : value_(std::move(error)) {}  // NOLINT
  bool ok() const { return std::holds_alternative<Message>(value_); }
  const Message& message() const { return std::get<Message>(value_); }
  Message& message() { return std::get<Message>(value_); }
  const DecodeError& error() const { return std::get<DecodeError>(value_); }

 private:
  std::variant<Message, DecodeError> value_;
};

}  // namespace emtrust
