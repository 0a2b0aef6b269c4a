#pragma once

// Shared by the per-type codec files only; not part of the layer's interface.

#include <igtlMessageHeader.h>

#include <cstring>
#include <string>

#include "IGTL/MessageCodec.h"

namespace emtrust::codec_detail {

// One received body with its already unpacked header.
struct Body {
  const MessageHeaderInfo& info;
  igtl::MessageHeader* header;
  const std::uint8_t* data;
  std::size_t size;
  double timestamp_s;
};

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
  return (message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) != 0;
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

Bytes EncodeTransform(const TransformMessage& message);
Bytes EncodeImage(const ImageMessage& message);
void EncodeImageInto(const ImageMessage& image, const std::uint8_t* pixels, std::size_t pixelBytes,
                     Bytes* message);
Bytes EncodeString(const StringMessage& message);
Bytes EncodeStatus(const StatusMessage& message);

}  // namespace emtrust::codec_detail
