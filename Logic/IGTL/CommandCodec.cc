// COMMAND and RTS_COMMAND (OpenIGTLink protocol 3), laid out by hand from the protocol's
// description, as OpenIGTLink 1.11 has no such message:
//
//   uint32     command id
//   uint8[128] command name, NUL-padded
//   uint16     encoding of the command (IANA MIBenum)
//   uint32     length of the command
//   uint8[]    the command, `length` bytes
//
// big-endian, the same for the answer. They travel with header version 2 (metadata).

#include <algorithm>

#include "Core/Geometry/InputError.h"
#include "IGTL/CodecDetail.h"
#include "IGTL/Crc64.h"

namespace emtrust::codec_detail {

namespace {

constexpr std::size_t kCommandNameBytes = 128;
constexpr std::size_t kCommandFixedBytes = 4 + kCommandNameBytes + 2 + 4;

bool IsPrintable(const std::string& text) {
  return std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return c >= 0x20 && c != 0x7f; });
}

}  // namespace

DecodeResult DecodeCommand(const Body& body, bool reply) {
  if (body.size < kCommandFixedBytes) {
    return ContentError(body, "body size", "at least " + ByteCount(kCommandFixedBytes),
                        ByteCount(body.size));
  }
  const std::size_t length = ReadUint32(body.data + 4 + kCommandNameBytes + 2);
  if (length != body.size - kCommandFixedBytes) {
    return ContentError(body, "command length",
                        ByteCount(body.size - kCommandFixedBytes) + " (the rest of the content)",
                        ByteCount(length));
  }
  if (!body.crcChecked && Crc64(body.data, body.size) != body.info.bodyCrc) return CrcError(body);
  CommandMessage command;
  command.deviceName = body.info.deviceName;
  command.timestamp_s = body.timestamp_s;
  command.reply = reply;
  command.commandId = ReadUint32(body.data);
  const auto* name = reinterpret_cast<const char*>(body.data + 4);
  command.commandName.assign(name, strnlen(name, kCommandNameBytes));
  const std::uint16_t encoding = ReadUint16(body.data + 4 + kCommandNameBytes);
  command.text.assign(reinterpret_cast<const char*>(body.data + kCommandFixedBytes), length);
  if (!IsPrintable(command.commandName)) {
    return ContentError(body, "command name", "printable text", "control characters");
  }
  if (encoding != kMibUsAscii && encoding != kMibUtf8) {
    return ContentError(body, "encoding", "3 (US-ASCII) or 106 (UTF-8)", std::to_string(encoding));
  }
  if (const std::size_t bad = FirstBadUtf8(command.text); bad != std::string::npos) {
    return ContentError(body, "command", "UTF-8",
                        "a malformed sequence at byte " + std::to_string(bad));
  }
  return Message(std::move(command));
}

Bytes EncodeCommand(const CommandMessage& message) {
  const std::string source = std::string("IGTL ") + (message.reply ? "RTS_COMMAND" : "COMMAND") +
                             " '" + message.deviceName + "'";
  if (message.commandName.size() > kCommandNameBytes) {
    throw InputError(source, "command name", "at most 128 bytes",
                     ByteCount(message.commandName.size()));
  }
  if (message.text.size() > 0xffffffffu || FirstBadUtf8(message.text) != std::string::npos) {
    throw InputError(source, "command", "UTF-8 text under 4 GB", "another value");
  }
  Bytes bytes(kIgtlHeaderSize);
  bytes.reserve(kIgtlHeaderSize + kCommandFixedBytes + message.text.size());
  AppendUint32(message.commandId, &bytes);
  bytes.insert(bytes.end(), message.commandName.begin(), message.commandName.end());
  bytes.resize(bytes.size() + kCommandNameBytes - message.commandName.size(), 0);
  AppendUint16(kMibUtf8, &bytes);
  AppendUint32(static_cast<std::uint32_t>(message.text.size()), &bytes);
  bytes.insert(bytes.end(), message.text.begin(), message.text.end());
  WriteMessageHeader(message.reply ? "RTS_COMMAND" : "COMMAND", message.deviceName,
                     message.timestamp_s, &bytes);
  return bytes;
}

}  // namespace emtrust::codec_detail
