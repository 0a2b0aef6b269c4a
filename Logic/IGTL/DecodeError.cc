#include "IGTL/DecodeError.h"

namespace emtrust {

const char* ToString(DecodeErrorKind kind) {
  switch (kind) {
    case DecodeErrorKind::kBadHeader:
      return "bad header";
    case DecodeErrorKind::kBodyTooLarge:
      return "body too large";
    case DecodeErrorKind::kTruncated:
      return "truncated";
    case DecodeErrorKind::kCrcMismatch:
      return "CRC mismatch";
    case DecodeErrorKind::kUnknownType:
      return "unknown type";
    case DecodeErrorKind::kUnsupportedVersion:
      return "unsupported version";
    case DecodeErrorKind::kBadContent:
      return "bad content";
  }
  return "?";
}

std::string DecodeError::Describe() const {
  std::string text = "IGTL ";
  text += deviceType.empty() ? std::string("message") : deviceType;
  if (!deviceName.empty()) text += " '" + deviceName + "'";
  text += ": ";
  text += ToString(kind);
  text += ": " + field + ": expected " + expected + ", got " + got;
  return text;
}

bool DecodeError::Skippable() const {
  return kind == DecodeErrorKind::kCrcMismatch || kind == DecodeErrorKind::kUnknownType ||
         kind == DecodeErrorKind::kUnsupportedVersion || kind == DecodeErrorKind::kBadContent;
}

}  // namespace emtrust
