// STRING and STATUS: the two text-carrying messages.

#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtl_string.h>

#include <algorithm>

#include "Core/Geometry/InputError.h"
#include "IGTL/CodecDetail.h"

namespace emtrust::codec_detail {

namespace {
constexpr std::size_t kStatusFixedBytes = 30;  // code (2), sub-code (8), error name (20)
}  // namespace

// Overlongs and surrogates are accepted: what matters here is that the text can be shown, not
// its canonical form.
std::size_t FirstBadUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80         ? 1
                               : (lead >> 5) == 6  ? 2
                               : (lead >> 4) == 14 ? 3
                               : (lead >> 3) == 30 ? 4
                                                   : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 2) return i;
    }
    i += length;
  }
  return std::string::npos;
}

DecodeResult DecodeString(const Body& body) {
  // igtl::StringMessage reads as many bytes as its own 4-byte header says.
  if (body.size < IGTL_STRING_HEADER_SIZE) {
    return ContentError(body, "body size", "at least " + ByteCount(IGTL_STRING_HEADER_SIZE),
                        ByteCount(body.size));
  }
  igtl_string_header textHeader;
  std::memcpy(&textHeader, body.data, IGTL_STRING_HEADER_SIZE);
  igtl_string_convert_byte_order(&textHeader);
  if (std::size_t{IGTL_STRING_HEADER_SIZE} + textHeader.length != body.size) {
    return ContentError(body, "string length",
                        ByteCount(body.size - IGTL_STRING_HEADER_SIZE) + " (the rest of the body)",
                        ByteCount(textHeader.length));
  }
  if (textHeader.encoding != kMibUtf8 && textHeader.encoding != kMibUsAscii) {
    return ContentError(body, "encoding", "106 (UTF-8) or 3 (US-ASCII)",
                        std::to_string(textHeader.encoding));
  }
  igtl::StringMessage::Pointer wire = igtl::StringMessage::New();
  if (!UnpackWithCrc(body, wire)) return CrcError(body);
  StringMessage text{body.info.deviceName, body.timestamp_s, wire->GetString()};
  if (const std::size_t bad = FirstBadUtf8(text.text); bad != std::string::npos) {
    return ContentError(body, "text", "UTF-8",
                        "a malformed sequence at byte " + std::to_string(bad));
  }
  return Message(std::move(text));
}

DecodeResult DecodeStatus(const Body& body) {
  // igtl::StatusMessage reads the status text up to a NUL, wherever that is.
  const auto* textBegin = body.data + std::min(body.size, kStatusFixedBytes);
  if (body.size <= kStatusFixedBytes ||
      std::find(textBegin, body.data + body.size, 0) == body.data + body.size) {
    return ContentError(body, "status string",
                        "a NUL-terminated text after the " + ByteCount(kStatusFixedBytes) +
                            " of code, sub-code and error name",
                        ByteCount(body.size) + " without a terminating NUL");
  }
  igtl::StatusMessage::Pointer wire = igtl::StatusMessage::New();
  if (!UnpackWithCrc(body, wire)) return CrcError(body);
  StatusMessage status;
  status.deviceName = body.info.deviceName;
  status.timestamp_s = body.timestamp_s;
  status.code = wire->GetCode();
  status.subCode = wire->GetSubCode();
  status.errorName = wire->GetErrorName();
  status.statusText = wire->GetStatusString();
  return Message(std::move(status));
}

Bytes EncodeString(const StringMessage& message) {
  if (message.text.size() > 0xffff) {
    throw InputError("IGTL STRING '" + message.deviceName + "'", "text", "at most 65535 bytes",
                     ByteCount(message.text.size()));
  }
  igtl::StringMessage::Pointer wire = igtl::StringMessage::New();
  wire->SetEncoding(kMibUtf8);
  wire->SetString(message.text.c_str());
  return PackToBytes(wire.GetPointer(), message.deviceName, message.timestamp_s);
}

Bytes EncodeStatus(const StatusMessage& message) {
  RequireFieldName(message.errorName, "STATUS", "error name");
  if (message.code < 0 || message.code > 0xffff) {
    throw InputError("IGTL STATUS '" + message.deviceName + "'", "code", "0 to 65535",
                     std::to_string(message.code));
  }
  igtl::StatusMessage::Pointer wire = igtl::StatusMessage::New();
  wire->SetCode(message.code);
  wire->SetSubCode(message.subCode);
  wire->SetErrorName(message.errorName.c_str());
  wire->SetStatusString(message.statusText.c_str());
  return PackToBytes(wire.GetPointer(), message.deviceName, message.timestamp_s);
}

}  // namespace emtrust::codec_detail
