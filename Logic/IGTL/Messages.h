#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// The OpenIGTLink messages EMTrust exchanges, as plain values (no library types), so that the
// logic and its tests never see igtl smart pointers. Timestamps are seconds since the epoch
// of the sender's clock, as the header carries them.

// Default OpenIGTLink port of PlusServer and Slicer's OpenIGTLinkIF.
constexpr std::uint16_t kDefaultIgtlPort = 18944;

// The key-value pairs a header-v2 message (OpenIGTLink 3) carries after its content, in the
// order they came: PlusServer's "TransformStatus" of a pose, Slicer's "MRMLNodeName", a command
// reply's "Status" and "Message". Empty for header-v1 messages, and what we send goes as
// header v1 unless it has some. Values are UTF-8 text.
using Metadata = std::vector<std::pair<std::string, std::string>>;

// The value of `key` (compared exactly), or nullptr.
const std::string* FindMetadata(const Metadata& metadata, std::string_view key);

struct TransformMessage {
  std::string deviceName;  // e.g. "ProbeToTracker", at most 20 characters on the wire
  Rigid3 transform = Rigid3::Identity();
  double timestamp_s = 0.0;
  Metadata metadata = {};
};

enum class PixelFormat { kGray8, kRgb8 };

inline int ComponentCount(PixelFormat format) { return format == PixelFormat::kRgb8 ? 3 : 1; }

// A 2D B-scan or video frame. Pixel (i, j) sits at image-frame point (i·sx, j·sy, 0) mm:
// the image frame has its origin at the centre of the first pixel, x along a row, y down the
// columns. `imageToReference` maps that frame (mm, no scaling) to the reference frame.
// On the wire the IMAGE origin is the position of the image *centre* instead, as PlusServer and
// Slicer have it; the codec converts (see ImageCodec.cc).
struct ImageMessage {
  std::string deviceName;
  double timestamp_s = 0.0;
  PixelFormat format = PixelFormat::kGray8;
  int width = 0;
  int height = 0;
  Eigen::Vector3d spacing_mm = Eigen::Vector3d::Ones();
  Rigid3 imageToReference = Rigid3::Identity();
  std::vector<std::uint8_t> pixels;  // row-major, width·height·components bytes (RGB interleaved)
  Metadata metadata = {};
};

struct StringMessage {
  std::string deviceName;
  double timestamp_s = 0.0;
  std::string text;  // UTF-8
  Metadata metadata = {};
};

// STATUS as the protocol defines it: code 1 is OK, 2 a generic error, and so on.
struct StatusMessage {
  std::string deviceName;
  double timestamp_s = 0.0;
  int code = 1;
  std::int64_t subCode = 0;
  std::string errorName;  // at most 20 characters on the wire
  std::string statusText;
  Metadata metadata = {};
};

// COMMAND and its answer RTS_COMMAND (OpenIGTLink 3): a command id the answer repeats, a name of
// at most 128 bytes, and a text, for PLUS's remote control the XML `<Command Name=".." ../>` or
// `<CommandReply Status=".." ../>`.
struct CommandMessage {
  std::string deviceName;
  double timestamp_s = 0.0;
  bool reply = false;  // RTS_COMMAND
  std::uint32_t commandId = 0;
  std::string commandName;
  std::string text;  // UTF-8
  Metadata metadata = {};
};

using Message =
    std::variant<TransformMessage, ImageMessage, StringMessage, StatusMessage, CommandMessage>;

// "TRANSFORM", "IMAGE", "STRING", "STATUS", "COMMAND" or "RTS_COMMAND": the header's device type.
std::string_view DeviceType(const Message& message);
const std::string& DeviceName(const Message& message);
const Metadata& MetadataOf(const Message& message);

}  // namespace emtrust
