#include "IGTL/Messages.h"

namespace emtrust {

namespace {
struct TypeOf {
  std::string_view operator()(const TransformMessage&) const { return "TRANSFORM"; }
  std::string_view operator()(const ImageMessage&) const { return "IMAGE"; }
  std::string_view operator()(const StringMessage&) const { return "STRING"; }
  std::string_view operator()(const StatusMessage&) const { return "STATUS"; }
  std::string_view operator()(const CommandMessage& m) const {
    return m.reply ? "RTS_COMMAND" : "COMMAND";
  }
};
}  // namespace

std::string_view DeviceType(const Message& message) { return std::visit(TypeOf{}, message); }

const std::string& DeviceName(const Message& message) {
  return std::visit([](const auto& m) -> const std::string& { return m.deviceName; }, message);
}

const Metadata& MetadataOf(const Message& message) {
  return std::visit([](const auto& m) -> const Metadata& { return m.metadata; }, message);
}

const std::string* FindMetadata(const Metadata& metadata, std::string_view key) {
  for (const auto& [k, value] : metadata) {
    if (k == key) return &value;
  }
  return nullptr;
}

}  // namespace emtrust
