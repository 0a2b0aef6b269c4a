#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "IGTL/DecodeError.h"
#include "IGTL/Messages.h"

namespace emtrust {

// Stateless OpenIGTLink codecs, built on the OpenIGTLink library's own message classes for
// packing, unpacking and CRC. Header version 1 (as PlusServer sends) and header version 2
// (OpenIGTLink 3, Slicer's OpenIGTLinkIF: an extended header and metadata around the content),
// which OpenIGTLink 1.11 cannot read, are both decoded: the library sees the content alone. The
// library trusts the sizes in what it unpacks, so every size is checked here before it is handed
// over.

using Bytes = std::vector<std::uint8_t>;

constexpr std::size_t kIgtlHeaderSize = 58;

struct DecodeLimits {
  std::uint64_t maxBodyBytes = 64u << 20;  // larger than any B-scan or video frame we expect
  RigidTolerance rigid;                    // float32 on the wire: ~1e-7, well inside 1e-3
};

// The fields of a 58-byte message header.
struct MessageHeaderInfo {
  std::uint16_t version = 1;
  std::string deviceType;
  std::string deviceName;
  std::uint64_t bodyBytes = 0;
  std::uint64_t bodyCrc = 0;  // as the header gives it
};

// Reads a header from the first kIgtlHeaderSize bytes of `bytes` (which must hold that many).
// Errors: kBadHeader (not a header: a version other than 1 to 3, unprintable type or name) and
// kBodyTooLarge. Version 3, which no protocol defines yet, passes here (its body size frames the
// stream as well) and is reported by Decode() as kUnsupportedVersion.
std::variant<MessageHeaderInfo, DecodeError> DecodeHeader(const std::uint8_t* bytes,
                                                          const DecodeLimits& limits = {});

// Decodes one whole message (header and body, nothing more). Never throws for bad input. A
// header-v2 message has its CRC checked over the whole body, its metadata in the message's
// `metadata`.
DecodeResult Decode(const std::uint8_t* bytes, std::size_t size, const DecodeLimits& limits = {});
inline DecodeResult Decode(const Bytes& bytes, const DecodeLimits& limits = {}) {
  return Decode(bytes.data(), bytes.size(), limits);
}

// Encodes one message: header version 1, unless it has metadata or is a COMMAND (OpenIGTLink 3
// only), which go as header version 2. Throws InputError for a value that cannot go on the wire
// (a name over 20 characters, pixels not matching the image size, ...): those are the caller's
// bugs or bad configuration, not network input.
Bytes Encode(const Message& message);

// Encodes an IMAGE whose `pixelBytes` pixels are borrowed from `pixels` (`image.pixels` is not
// read) into `message`, reusing its capacity: a frame goes on the wire with one copy.
void EncodeImageInto(const ImageMessage& image, const std::uint8_t* pixels, std::size_t pixelBytes,
                     Bytes* message);

}  // namespace emtrust
