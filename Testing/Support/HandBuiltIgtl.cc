#include "Support/HandBuiltIgtl.h"

#include <igtl_util.h>

#include <cmath>
#include <cstring>

namespace emtrust::wire {

void Put16(std::uint16_t value, Bytes* out) {
  out->push_back(static_cast<std::uint8_t>(value >> 8));
  out->push_back(static_cast<std::uint8_t>(value & 0xff));
}

void Put32(std::uint32_t value, Bytes* out) {
  Put16(static_cast<std::uint16_t>(value >> 16), out);
  Put16(static_cast<std::uint16_t>(value & 0xffff), out);
}

void Put64(std::uint64_t value, Bytes* out) {
  Put32(static_cast<std::uint32_t>(value >> 32), out);
  Put32(static_cast<std::uint32_t>(value & 0xffffffffu), out);
}

void PutFloat(float value, Bytes* out) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  Put32(bits, out);
}

void PutText(const std::string& text, std::size_t fieldBytes, Bytes* out) {
  for (std::size_t i = 0; i < fieldBytes; ++i) {
    out->push_back(i < text.size() ? static_cast<std::uint8_t>(text[i]) : 0);
  }
}

Bytes Message(std::uint16_t version, const std::string& type, const std::string& deviceName,
              double timestamp_s, const Bytes& body) {
  Bytes out;
  Put16(version, &out);
  PutText(type, 12, &out);
  PutText(deviceName, 20, &out);
  // Seconds in the upper 32 bits, the fraction of a second in units of 2^-32 in the lower.
  const double seconds = std::floor(timestamp_s);
  Put32(static_cast<std::uint32_t>(seconds), &out);
  Put32(static_cast<std::uint32_t>((timestamp_s - seconds) * 4294967296.0), &out);
  Put64(body.size(), &out);
  Bytes copy = body;
  Put64(crc64(copy.data(), copy.size(), crc64(nullptr, 0, 0ULL)), &out);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

Bytes Version2Body(const Bytes& content, const std::vector<MetaPair>& metadata,
                   std::uint32_t messageId, std::size_t extraExtendedBytes) {
  std::size_t metadataBytes = 0;
  for (const MetaPair& pair : metadata) metadataBytes += pair.key.size() + pair.value.size();
  Bytes out;
  Put16(static_cast<std::uint16_t>(12 + extraExtendedBytes), &out);
  Put16(static_cast<std::uint16_t>(2 + 8 * metadata.size()), &out);
  Put32(static_cast<std::uint32_t>(metadataBytes), &out);
  Put32(messageId, &out);
  out.resize(out.size() + extraExtendedBytes, 0xee);
  out.insert(out.end(), content.begin(), content.end());
  Put16(static_cast<std::uint16_t>(metadata.size()), &out);
  for (const MetaPair& pair : metadata) {
    Put16(static_cast<std::uint16_t>(pair.key.size()), &out);
    Put16(pair.encoding, &out);
    Put32(static_cast<std::uint32_t>(pair.value.size()), &out);
  }
  for (const MetaPair& pair : metadata) {
    out.insert(out.end(), pair.key.begin(), pair.key.end());
    out.insert(out.end(), pair.value.begin(), pair.value.end());
  }
  return out;
}

Bytes TransformContent(const Eigen::Matrix4d& matrix) {
  Bytes out;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) PutFloat(static_cast<float>(matrix(r, c)), &out);
  }
  return out;
}

Bytes StringContent(const std::string& text, std::uint16_t encoding) {
  Bytes out;
  Put16(encoding, &out);
  Put16(static_cast<std::uint16_t>(text.size()), &out);
  out.insert(out.end(), text.begin(), text.end());
  return out;
}

Bytes StatusContent(std::uint16_t code, const std::string& errorName, const std::string& text) {
  Bytes out;
  Put16(code, &out);
  Put64(0, &out);
  PutText(errorName, 20, &out);
  out.insert(out.end(), text.begin(), text.end());
  out.push_back(0);
  return out;
}

Bytes ImageContent(int width, int height, float spacing_mm,
                   const std::vector<std::uint8_t>& pixels) {
  Bytes out;
  Put16(1, &out);    // image header version
  out.push_back(1);  // components
  out.push_back(3);  // scalar type: uint8
  out.push_back(1);  // big endian
  out.push_back(1);  // RAS
  Put16(static_cast<std::uint16_t>(width), &out);
  Put16(static_cast<std::uint16_t>(height), &out);
  Put16(1, &out);
  // Axes i, j, k scaled by the spacing, then the centre of the image (identity orientation).
  const float axes[3][3] = {{spacing_mm, 0, 0}, {0, spacing_mm, 0}, {0, 0, spacing_mm}};
  for (const auto& axis : axes) {
    for (const float v : axis) PutFloat(v, &out);
  }
  PutFloat(0.5f * (width - 1) * spacing_mm, &out);
  PutFloat(0.5f * (height - 1) * spacing_mm, &out);
  PutFloat(0.0f, &out);
  for (int a = 0; a < 3; ++a) Put16(0, &out);
  Put16(static_cast<std::uint16_t>(width), &out);
  Put16(static_cast<std::uint16_t>(height), &out);
  Put16(1, &out);
  out.insert(out.end(), pixels.begin(), pixels.end());
  return out;
}

Bytes CommandContent(std::uint32_t commandId, const std::string& name, const std::string& text,
                     std::uint16_t encoding) {
  Bytes out;
  Put32(commandId, &out);
  PutText(name, 128, &out);
  Put16(encoding, &out);
  Put32(static_cast<std::uint32_t>(text.size()), &out);
  out.insert(out.end(), text.begin(), text.end());
  return out;
}

Bytes PlusStringCommand(const std::string& id, const std::string& xml) {
  return Message(1, "STRING", "CMD_" + id, 0.0, StringContent(xml));
}

Bytes Version2Command(const std::string& deviceName, std::uint32_t commandId,
                      const std::string& name, const std::string& xml) {
  return Message(2, "COMMAND", deviceName, 0.0,
                 Version2Body(CommandContent(commandId, name, xml), {}, commandId));
}

}  // namespace emtrust::wire
