#include "IGTL/MessageCodec.h"

#include <igtlTimeStamp.h>
#include <igtl_header.h>

#include <algorithm>
#include <cstring>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/TransformName.h"
#include "IGTL/CodecDetail.h"
#include "IGTL/Crc64.h"
#include "IGTL/IgtlCompat.h"

namespace emtrust {
namespace codec_detail {

DecodeError ContentError(const Body& body, std::string field, std::string expected,
                         std::string got) {
  return {DecodeErrorKind::kBadContent, body.info.deviceType,
          body.info.deviceName,         std::move(field),
          std::move(expected),          std::move(got)};
}

DecodeError CrcError(const Body& body) {
  return {
      DecodeErrorKind::kCrcMismatch,    body.info.deviceType,         body.info.deviceName, "body",
      "the CRC-64 given in the header", "a body with a different CRC"};
}

Bytes PackToBytes(igtl::MessageBase* message, const std::string& deviceName, double timestamp_s) {
  message->SetDeviceName(deviceName.c_str());
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  stamp->SetTime(timestamp_s);
  message->SetTimeStamp(stamp);
  message->Pack();
  const auto* packed = static_cast<const std::uint8_t*>(message->GetPackPointer());
  return Bytes(packed, packed + message->GetPackSize());
}

void WriteMessageHeader(const char* type, const std::string& deviceName, double timestamp_s,
                        Bytes* message) {
  igtl_header header{};
  VersionField(header) = IGTL_HEADER_VERSION;
  // NUL-padded, and not NUL-terminated when the name fills its field.
  std::memcpy(header.name, type, std::min(std::strlen(type), sizeof header.name));
  std::memcpy(header.device_name, deviceName.data(),
              std::min(deviceName.size(), sizeof header.device_name));
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  stamp->SetTime(timestamp_s);
  header.timestamp = stamp->GetTimeStampUint64();
  header.body_size = message->size() - kIgtlHeaderSize;
  header.crc = Crc64(message->data() + kIgtlHeaderSize, header.body_size);
  igtl_header_convert_byte_order(&header);
  std::memcpy(message->data(), &header, kIgtlHeaderSize);
}

void RequireFieldName(const std::string& name, const char* type, const char* field) {
  if (name.size() > kMaxWireNameLength) {
    throw InputError(std::string("IGTL ") + type + " '" + name + "'", field,
                     "at most 20 characters", std::to_string(name.size()));
  }
}

std::string ByteCount(std::size_t bytes) { return std::to_string(bytes) + " bytes"; }

}  // namespace codec_detail

namespace {

// Device type and name are NUL-padded ASCII; a control character means this is not a header
// (a desynchronised stream or garbage), and nothing after it can be trusted.
bool IsPrintable(const std::string& text) {
  for (unsigned char c : text) {
    if (c < 0x20 || c == 0x7f) return false;
  }
  return true;
}

std::string FixedField(const char* field, std::size_t size) {
  return std::string(field, strnlen(field, size));
}

DecodeError HeaderError(DecodeErrorKind kind, const MessageHeaderInfo& info, std::string field,
                        std::string expected, std::string got) {
  return {kind,          info.deviceType, info.deviceName, std::move(field), std::move(expected),
          std::move(got)};
}

}  // namespace

std::variant<MessageHeaderInfo, DecodeError> DecodeHeader(const std::uint8_t* bytes,
                                                          const DecodeLimits& limits) {
  igtl_header raw;
  std::memcpy(&raw, bytes, sizeof raw);
  igtl_header_convert_byte_order(&raw);
  MessageHeaderInfo info;
  info.version = VersionField(raw);
  info.deviceType = FixedField(raw.name, IGTL_HEADER_TYPE_SIZE);
  info.deviceName = FixedField(raw.device_name, IGTL_HEADER_NAME_SIZE);
  info.bodyBytes = raw.body_size;
  info.bodyCrc = raw.crc;
  if (info.deviceType.empty() || !IsPrintable(info.deviceType) || !IsPrintable(info.deviceName)) {
    return HeaderError(DecodeErrorKind::kBadHeader, {}, "device type and name",
                       "printable ASCII text", "control characters (not an OpenIGTLink header)");
  }
  if (info.version < 1 || info.version > 3) {
    return HeaderError(DecodeErrorKind::kBadHeader, info, "header version", "1 or 2",
                       std::to_string(info.version));
  }
  if (info.bodyBytes > limits.maxBodyBytes) {
    return HeaderError(DecodeErrorKind::kBodyTooLarge, info, "body size",
                       "at most " + std::to_string(limits.maxBodyBytes) + " bytes",
                       std::to_string(info.bodyBytes) + " bytes");
  }
  return info;
}

namespace {

DecodeResult DecodeBody(const codec_detail::Body& body, const DecodeLimits& limits) {
  const std::string& type = body.info.deviceType;
  if (type == "TRANSFORM") return codec_detail::DecodeTransform(body, limits);
  if (type == "IMAGE") return codec_detail::DecodeImage(body, limits);
  if (type == "STRING") return codec_detail::DecodeString(body);
  if (type == "STATUS") return codec_detail::DecodeStatus(body);
  if (type == "COMMAND") return codec_detail::DecodeCommand(body, false);
  if (type == "RTS_COMMAND") return codec_detail::DecodeCommand(body, true);
  return DecodeError{DecodeErrorKind::kUnknownType,
                     type,
                     body.info.deviceName,
                     "device type",
                     "TRANSFORM, IMAGE, STRING, STATUS, COMMAND or RTS_COMMAND",
                     type};
}

// The content of one message (a v1 body, or the part of a v2 body between extended header and
// metadata) decoded with a header that describes it alone, as the library's classes want it.
DecodeResult DecodeContent(const std::uint8_t* headerBytes, const MessageHeaderInfo& info,
                           const std::uint8_t* content, std::size_t contentSize, bool crcChecked,
                           const DecodeLimits& limits) {
  igtl_header raw;
  std::memcpy(&raw, headerBytes, sizeof raw);
  igtl_header_convert_byte_order(&raw);
  VersionField(raw) = IGTL_HEADER_VERSION;
  raw.body_size = contentSize;
  igtl_header_convert_byte_order(&raw);
  igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
  header->InitPack();
  std::memcpy(header->GetPackPointer(), &raw, kIgtlHeaderSize);
  header->Unpack();
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  header->GetTimeStamp(stamp);
  const codec_detail::Body body{info,        header.GetPointer(),   content,
                                contentSize, stamp->GetTimeStamp(), crcChecked};
  return DecodeBody(body, limits);
}

// Header version 2: the CRC over the whole body first, so that no size in it is trusted before.
DecodeResult DecodeVersion2(const std::uint8_t* bytes, const MessageHeaderInfo& info,
                            const DecodeLimits& limits) {
  const std::uint8_t* body = bytes + kIgtlHeaderSize;
  const std::size_t bodySize = static_cast<std::size_t>(info.bodyBytes);
  if (Crc64(body, bodySize) != info.bodyCrc) {
    return DecodeError{DecodeErrorKind::kCrcMismatch,
                       info.deviceType,
                       info.deviceName,
                       "body",
                       "the CRC-64 given in the header",
                       "a body with a different CRC"};
  }
  auto layout = codec_detail::ReadVersion2Layout(info, body, bodySize);
  if (auto* error = std::get_if<DecodeError>(&layout)) return *error;
  const auto& parts = std::get<codec_detail::Version2Layout>(layout);
  auto metadata = codec_detail::ReadMetadata(info, body, parts);
  if (auto* error = std::get_if<DecodeError>(&metadata)) return *error;
  DecodeResult result =
      DecodeContent(bytes, info, body + parts.contentOffset, parts.contentSize, true, limits);
  if (result.ok()) {
    std::visit([&](auto& m) { m.metadata = std::move(std::get<Metadata>(metadata)); },
               result.message());
  }
  return result;
}

}  // namespace

DecodeResult Decode(const std::uint8_t* bytes, std::size_t size, const DecodeLimits& limits) {
  if (size < kIgtlHeaderSize) {
    return DecodeError{
        DecodeErrorKind::kTruncated,  "", "", "header", codec_detail::ByteCount(kIgtlHeaderSize),
        codec_detail::ByteCount(size)};
  }
  auto parsed = DecodeHeader(bytes, limits);
  if (auto* error = std::get_if<DecodeError>(&parsed)) return *error;
  const auto& info = std::get<MessageHeaderInfo>(parsed);
  if (info.version > 2) {
    return HeaderError(DecodeErrorKind::kUnsupportedVersion, info, "header version", "1 or 2",
                       std::to_string(info.version));
  }
  const std::size_t bodySize = size - kIgtlHeaderSize;
  if (bodySize != info.bodyBytes) {
    const auto kind =
        bodySize < info.bodyBytes ? DecodeErrorKind::kTruncated : DecodeErrorKind::kBadContent;
    return HeaderError(kind, info, "body", codec_detail::ByteCount(info.bodyBytes),
                       codec_detail::ByteCount(bodySize));
  }
  if (info.version == 2) return DecodeVersion2(bytes, info, limits);
  return DecodeContent(bytes, info, bytes + kIgtlHeaderSize, bodySize, false, limits);
}

void EncodeImageInto(const ImageMessage& image, const std::uint8_t* pixels, std::size_t pixelBytes,
                     Bytes* message) {
  RequireWireName(image.deviceName, "IGTL IMAGE");
  codec_detail::EncodeImageInto(image, pixels, pixelBytes, message);
  if (!image.metadata.empty()) {
    *message = codec_detail::WrapVersion2(*message, image.metadata,
                                          "IGTL IMAGE '" + image.deviceName + "'");
  }
}

Bytes Encode(const Message& message) {
  struct Encoder {
    Bytes operator()(const TransformMessage& m) const { return codec_detail::EncodeTransform(m); }
    Bytes operator()(const ImageMessage& m) const { return codec_detail::EncodeImage(m); }
    Bytes operator()(const StringMessage& m) const { return codec_detail::EncodeString(m); }
    Bytes operator()(const StatusMessage& m) const { return codec_detail::EncodeStatus(m); }
    Bytes operator()(const CommandMessage& m) const { return codec_detail::EncodeCommand(m); }
  };
  const std::string source = std::string("IGTL ") + std::string(DeviceType(message));
  RequireWireName(DeviceName(message), source);
  Bytes version1 = std::visit(Encoder{}, message);
  // COMMAND exists only in OpenIGTLink 3, which always sends it with header version 2.
  const Metadata& metadata = MetadataOf(message);
  if (metadata.empty() && !std::holds_alternative<CommandMessage>(message)) return version1;
  return codec_detail::WrapVersion2(version1, metadata, source + " '" + DeviceName(message) + "'");
}

}  // namespace emtrust
