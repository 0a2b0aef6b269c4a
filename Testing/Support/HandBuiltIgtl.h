#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

// OpenIGTLink messages laid out byte by byte from the protocol's description (openigtlink.org,
// protocol 3: header, extended header, metadata, COMMAND), not through EMTrust's codec, so that
// tests check the codec against the protocol rather than against itself. The CRC is the
// OpenIGTLink library's.
namespace emtrust::wire {

using Bytes = std::vector<std::uint8_t>;

void Put16(std::uint16_t value, Bytes* out);
void Put32(std::uint32_t value, Bytes* out);
void Put64(std::uint64_t value, Bytes* out);
void PutFloat(float value, Bytes* out);
void PutText(const std::string& text, std::size_t fieldBytes, Bytes* out);  // NUL-padded

// One metadata pair with the encoding its header gives (IANA MIBenum; 3 US-ASCII, 106 UTF-8).
struct MetaPair {
  std::string key;
  std::string value;
  std::uint16_t encoding = 3;
};

// The 58-byte header for `body` (its size and CRC-64) and the body after it.
Bytes Message(std::uint16_t version, const std::string& type, const std::string& deviceName,
              double timestamp_s, const Bytes& body);
// A header-v2 body: the extended header (12 bytes, plus `extraExtendedBytes` of fields a newer
// sender may add), the content, the metadata header and the metadata.
Bytes Version2Body(const Bytes& content, const std::vector<MetaPair>& metadata,
                   std::uint32_t messageId = 0, std::size_t extraExtendedBytes = 0);

// Contents (the v1 body): TRANSFORM's 12 floats (the rotation's columns, then the translation),
// STRING's encoding, length and text, STATUS's code, sub-code, error name and NUL-ended text,
// an 8-bit IMAGE with its origin at the image centre, COMMAND's id, 128-byte name, encoding,
// length and text.
Bytes TransformContent(const Eigen::Matrix4d& matrix);
Bytes StringContent(const std::string& text, std::uint16_t encoding = 3);
Bytes StatusContent(std::uint16_t code, const std::string& errorName, const std::string& text);
Bytes ImageContent(int width, int height, float spacing_mm,
                   const std::vector<std::uint8_t>& pixels);
Bytes CommandContent(std::uint32_t commandId, const std::string& name, const std::string& text,
                     std::uint16_t encoding = 3);

// What PLUS 2.9's remote-control client sends: STRING "CMD_<id>", header v1, with the XML.
Bytes PlusStringCommand(const std::string& id, const std::string& xml);
// What an OpenIGTLink 3 client sends: COMMAND, header v2, no metadata pairs.
Bytes Version2Command(const std::string& deviceName, std::uint32_t commandId,
                      const std::string& name, const std::string& xml);

}  // namespace emtrust::wire
