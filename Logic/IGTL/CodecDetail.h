#pragma once

// Shared by the per-type codec files only; not part of the layer's interface.

#include <igtlMessageHeader.h>

#include <cstring>
#include <string>
#include <variant>

#include "IGTL/MessageCodec.h"

namespace emtrust::codec_detail {

// One received content (the whole body of a header-v1 message, the part between extended header
// and metadata of a header-v2 one) with its already unpacked header, whose body size is the
// content's. `crcChecked`: the CRC, which covers a v2 message's whole body, has been checked.
struct Body {
  const MessageHeaderInfo& info;
  igtl::MessageHeader* header;
  const std::uint8_t* data;
  std::size_t size;
  double timestamp_s;
  bool crcChecked = false;
};

// Where a header-v2 body puts its parts (OpenIGTLink 3: extended header, content, metadata
// header, metadata), offsets from the body's first byte.
struct Version2Layout {
  std::size_t contentOffset = 0;
  std::size_t contentSize = 0;
  std::size_t metadataHeaderOffset = 0;
  std::size_t metadataHeaderSize = 0;
  std::size_t metadataSize = 0;
  std::uint32_t messageId = 0;
};

constexpr std::size_t kExtendedHeaderSize = 12;
constexpr std::uint16_t kMibUsAscii = 3;
constexpr std::uint16_t kMibUtf8 = 106;

// The layout of a header-v2 `body` of `size` bytes, every size checked against it.
std::variant<Version2Layout, DecodeError> ReadVersion2Layout(const MessageHeaderInfo& info,
                                                             const std::uint8_t* body,
                                                             std::size_t size);
// The key-value pairs of a v2 body laid out as `layout`: ASCII keys, US-ASCII or UTF-8 values.
std::variant<Metadata, DecodeError> ReadMetadata(const MessageHeaderInfo& info,
                                                 const std::uint8_t* body,
                                                 const Version2Layout& layout);
// The header-v2 form of an encoded header-v1 message: its content between an extended header
// and `metadata`, the CRC over all of it. Throws InputError naming `source` for metadata that does
// not fit.
Bytes WrapVersion2(const Bytes& version1, const Metadata& metadata, const std::string& source,
                   std::uint32_t messageId = 0);

// Byte offset of the first malformed UTF-8 sequence, or npos.
std::size_t FirstBadUtf8(const std::string& text);
std::uint16_t ReadUint16(const std::uint8_t* bytes);
std::uint32_t ReadUint32(const std::uint8_t* bytes);
void AppendUint16(std::uint16_t value, Bytes* out);
void AppendUint32(std::uint32_t value, Bytes* out);

DecodeError ContentError(const Body& body, std::string field, std::string expected,
                         std::string got);
DecodeError CrcError(const Body& body);

// Hands the body to an igtl message and unpacks it with the CRC check; false on a CRC mismatch.
// The caller has checked every size the library will read.
template <class IgtlMessagePointer>
bool UnpackWithCrc(const Body& body, IgtlMessagePointer& message) {
  message->SetMessageHeader(body.header);
  message->AllocatePack();
  std::memcpy(message->GetPackBodyPointer(), body.data, body.size);
  return (message->Unpack(body.crcChecked ? 0 : 1) & igtl::MessageHeader::UNPACK_BODY) != 0;
}

// Sets name and timestamp, packs, and copies the packed bytes out.
Bytes PackToBytes(igtl::MessageBase* message, const std::string& deviceName, double timestamp_s);

// Fills the first kIgtlHeaderSize bytes of `message` (version 1, the CRC of the body after them),
// for codecs that lay out their body themselves rather than through an igtl message's Pack().
void WriteMessageHeader(const char* type, const std::string& deviceName, double timestamp_s,
                        Bytes* message);

// Throws InputError unless `name` fits a 20-character name field.
void RequireFieldName(const std::string& name, const char* type, const char* field);

std::string ByteCount(std::size_t bytes);

DecodeResult DecodeTransform(const Body& body, const DecodeLimits& limits);
DecodeResult DecodeImage(const Body& body, const DecodeLimits& limits);
DecodeResult DecodeString(const Body& body);
DecodeResult DecodeStatus(const Body& body);
DecodeResult DecodeCommand(const Body& body, bool reply);

Bytes EncodeTransform(const TransformMessage& message);
Bytes EncodeImage(const ImageMessage& message);
void EncodeImageInto(const ImageMessage& image, const std::uint8_t* pixels, std::size_t pixelBytes,
                     Bytes* message);
Bytes EncodeString(const StringMessage& message);
Bytes EncodeStatus(const StatusMessage& message);
Bytes EncodeCommand(const CommandMessage& message);

}  // namespace emtrust::codec_detail
