#include "IGTL/Messages.h"

namespace emtrust {

namespace {
struct TypeOf {
  std::string_view operator()(const TransformMessage&) const { return "TRANSFORM"; }
  std::string_view operator()(const ImageMessage&) const { return "IMAGE"; }
  std::string_view operator()(const StringMessage&) const { return "STRING"; }
  std::string_view operator()(const StatusMessage&) const { return "STATUS"; }
};
}  // namespace

std::string_view DeviceType(const Message& message) { return std::visit(TypeOf{}, message); }

const std::string& DeviceName(const Message& message) {
  return std::visit([](const auto& m) -> const std::string& { return m.deviceName; }, message);
}

}  // namespace emtrust
