// Header version 2 (OpenIGTLink protocol 3): the body is an extended header, the content a
// header-v1 message would carry, a metadata header and the metadata. Laid out here by hand,
// from the protocol's description, because OpenIGTLink 1.11 knows none of it:
//
//   extended header  uint16 its own size (12 here; a sender may append fields, skipped)
//                    uint16 metadata header size: 2 + 8 per pair (0: no metadata at all)
//                    uint32 metadata size: the keys and values, all of them
//                    uint32 message id
//   content          body size − extended header − metadata header − metadata bytes
//   metadata header  uint16 pair count, then per pair: uint16 key size, uint16 value encoding
//                    (IANA MIBenum), uint32 value size
//   metadata         key 0, value 0, key 1, value 1, ...
//
// All numbers big-endian; the header's CRC-64 covers the whole body.

#include <igtl_header.h>

#include <limits>

#include "Core/Geometry/InputError.h"
#include "IGTL/CodecDetail.h"
#include "IGTL/Crc64.h"
#include "IGTL/IgtlCompat.h"

namespace emtrust::codec_detail {

std::uint16_t ReadUint16(const std::uint8_t* bytes) {
  return static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]);
}

std::uint32_t ReadUint32(const std::uint8_t* bytes) {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) |
         (std::uint32_t{bytes[2]} << 8) | std::uint32_t{bytes[3]};
}

void AppendUint16(std::uint16_t value, Bytes* out) {
  out->push_back(static_cast<std::uint8_t>(value >> 8));
  out->push_back(static_cast<std::uint8_t>(value));
}

void AppendUint32(std::uint32_t value, Bytes* out) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out->push_back(static_cast<std::uint8_t>(value >> shift));
}

namespace {

constexpr std::size_t kMetadataEntryBytes = 8;  // key size, value encoding, value size
constexpr std::size_t kIndexCountBytes = 2;

DecodeError LayoutError(const MessageHeaderInfo& info, std::string field, std::string expected,
                        std::string got) {
  return {DecodeErrorKind::kBadContent, info.deviceType, info.deviceName, std::move(field),
          std::move(expected),          std::move(got)};
}

bool IsPrintableAscii(const std::string& text) {
  for (const unsigned char c : text) {
    if (c < 0x20 || c > 0x7e) return false;
  }
  return !text.empty();
}

}  // namespace

std::variant<Version2Layout, DecodeError> ReadVersion2Layout(const MessageHeaderInfo& info,
                                                             const std::uint8_t* body,
                                                             std::size_t size) {
  if (size < kExtendedHeaderSize) {
    return LayoutError(info, "extended header",
                       "at least " + ByteCount(kExtendedHeaderSize) + " (header version 2)",
                       ByteCount(size) + " of body");
  }
  Version2Layout layout;
  const std::size_t extendedSize = ReadUint16(body);
  layout.metadataHeaderSize = ReadUint16(body + 2);
  layout.metadataSize = ReadUint32(body + 4);
  layout.messageId = ReadUint32(body + 8);
  if (extendedSize < kExtendedHeaderSize || extendedSize > size) {
    return LayoutError(info, "extended header size",
                       ByteCount(kExtendedHeaderSize) + " to the body's " + ByteCount(size),
                       ByteCount(extendedSize));
  }
  const std::size_t rest = size - extendedSize;
  if (layout.metadataHeaderSize > rest || layout.metadataSize > rest - layout.metadataHeaderSize) {
    return LayoutError(info, "metadata sizes",
                       "at most the " + ByteCount(rest) + " after the extended header",
                       ByteCount(layout.metadataHeaderSize) + " of metadata header and " +
                           ByteCount(layout.metadataSize) + " of metadata");
  }
  layout.contentOffset = extendedSize;
  layout.contentSize = rest - layout.metadataHeaderSize - layout.metadataSize;
  layout.metadataHeaderOffset = extendedSize + layout.contentSize;
  return layout;
}

std::variant<Metadata, DecodeError> ReadMetadata(const MessageHeaderInfo& info,
                                                 const std::uint8_t* body,
                                                 const Version2Layout& layout) {
  Metadata metadata;
  if (layout.metadataHeaderSize == 0) {
    if (layout.metadataSize == 0) return metadata;
    return LayoutError(info, "metadata header size", "the index count before the metadata",
                       "0 bytes before " + ByteCount(layout.metadataSize) + " of metadata");
  }
  const std::uint8_t* header = body + layout.metadataHeaderOffset;
  const std::size_t count = layout.metadataHeaderSize >= kIndexCountBytes ? ReadUint16(header) : 0;
  if (layout.metadataHeaderSize != kIndexCountBytes + count * kMetadataEntryBytes) {
    return LayoutError(info, "metadata header size",
                       "2 + 8 per pair (" + std::to_string(count) + " pairs: " +
                           ByteCount(kIndexCountBytes + count * kMetadataEntryBytes) + ")",
                       ByteCount(layout.metadataHeaderSize));
  }
  const std::uint8_t* next = header + layout.metadataHeaderSize;
  std::size_t left = layout.metadataSize;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* entry = header + kIndexCountBytes + i * kMetadataEntryBytes;
    const std::size_t keySize = ReadUint16(entry);
    const std::uint16_t encoding = ReadUint16(entry + 2);
    const std::size_t valueSize = ReadUint32(entry + 4);
    const std::string where = "metadata pair " + std::to_string(i);
    if (keySize > left || valueSize > left - keySize) {
      return LayoutError(
          info, where, "key and value within the metadata size",
          ByteCount(keySize) + " + " + ByteCount(valueSize) + " with " + ByteCount(left) + " left");
    }
    std::string key(reinterpret_cast<const char*>(next), keySize);
    std::string value(reinterpret_cast<const char*>(next + keySize), valueSize);
    next += keySize + valueSize;
    left -= keySize + valueSize;
    if (!IsPrintableAscii(key)) {
      return LayoutError(info, where + " key", "printable ASCII", "empty or other bytes");
    }
    if (encoding != kMibUsAscii && encoding != kMibUtf8) {
      return LayoutError(info, "metadata '" + key + "' encoding", "3 (US-ASCII) or 106 (UTF-8)",
                         std::to_string(encoding));
    }
    if (const std::size_t bad = FirstBadUtf8(value); bad != std::string::npos) {
      return LayoutError(info, "metadata '" + key + "' value", "UTF-8",
                         "a malformed sequence at byte " + std::to_string(bad));
    }
    metadata.emplace_back(std::move(key), std::move(value));
  }
  if (left != 0) {
    return LayoutError(info, "metadata size",
                       ByteCount(layout.metadataSize - left) + " (the pairs' keys and values)",
                       ByteCount(layout.metadataSize));
  }
  return metadata;
}

namespace {

void RequireEncodableMetadata(const std::string& source, const Metadata& metadata) {
  const std::size_t maxPairs = (0xffff - kIndexCountBytes) / kMetadataEntryBytes;
  if (metadata.size() > maxPairs) {
    throw InputError(source, "metadata", "at most " + std::to_string(maxPairs) + " pairs",
                     std::to_string(metadata.size()));
  }
  for (const auto& [key, value] : metadata) {
    if (!IsPrintableAscii(key) || key.size() > 0xffff) {
      throw InputError(source, "metadata key", "1 to 65535 printable ASCII characters",
                       "'" + key + "'");
    }
    if (value.size() > std::numeric_limits<std::uint32_t>::max() ||
        FirstBadUtf8(value) != std::string::npos) {
      throw InputError(source, "metadata '" + key + "'", "a UTF-8 value under 4 GB",
                       "another value");
    }
  }
}

bool IsAscii(const std::string& text) {
  for (const unsigned char c : text) {
    if (c >= 0x80) return false;
  }
  return true;
}

}  // namespace

Bytes WrapVersion2(const Bytes& version1, const Metadata& metadata, const std::string& source,
                   std::uint32_t messageId) {
  RequireEncodableMetadata(source, metadata);
  std::size_t metadataSize = 0;
  for (const auto& [key, value] : metadata) metadataSize += key.size() + value.size();
  if (metadataSize > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError(source, "metadata", "under 4 GB in all", ByteCount(metadataSize));
  }
  const std::size_t metadataHeaderSize = kIndexCountBytes + metadata.size() * kMetadataEntryBytes;
  Bytes message(version1.begin(), version1.begin() + kIgtlHeaderSize);
  message.reserve(version1.size() + kExtendedHeaderSize + metadataHeaderSize + metadataSize);
  AppendUint16(kExtendedHeaderSize, &message);
  AppendUint16(static_cast<std::uint16_t>(metadataHeaderSize), &message);
  AppendUint32(static_cast<std::uint32_t>(metadataSize), &message);
  AppendUint32(messageId, &message);
  message.insert(message.end(), version1.begin() + kIgtlHeaderSize, version1.end());
  AppendUint16(static_cast<std::uint16_t>(metadata.size()), &message);
  for (const auto& [key, value] : metadata) {
    AppendUint16(static_cast<std::uint16_t>(key.size()), &message);
    AppendUint16(IsAscii(value) ? kMibUsAscii : kMibUtf8, &message);
    AppendUint32(static_cast<std::uint32_t>(value.size()), &message);
  }
  for (const auto& [key, value] : metadata) {
    message.insert(message.end(), key.begin(), key.end());
    message.insert(message.end(), value.begin(), value.end());
  }
  igtl_header header;
  std::memcpy(&header, message.data(), kIgtlHeaderSize);
  igtl_header_convert_byte_order(&header);
  VersionField(header) = 2;
  header.body_size = message.size() - kIgtlHeaderSize;
  header.crc = Crc64(message.data() + kIgtlHeaderSize, header.body_size);
  igtl_header_convert_byte_order(&header);
  std::memcpy(message.data(), &header, kIgtlHeaderSize);
  return message;
}

}  // namespace emtrust::codec_detail
