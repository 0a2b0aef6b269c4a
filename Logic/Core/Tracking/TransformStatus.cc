#include "Core/Tracking/TransformStatus.h"

#include <array>
#include <utility>

namespace emtrust {
namespace {

constexpr std::array<std::pair<TransformStatus, std::string_view>, 11> kNames{{
    {TransformStatus::kOk, "OK"},
    {TransformStatus::kMissing, "MISSING"},
    {TransformStatus::kOutOfView, "OUT_OF_VIEW"},
    {TransformStatus::kOutOfVolume, "OUT_OF_VOLUME"},
    {TransformStatus::kSwitch1On, "SWITCH1_ON"},
    {TransformStatus::kSwitch2On, "SWITCH2_ON"},
    {TransformStatus::kSwitch3On, "SWITCH3_ON"},
    {TransformStatus::kRequestTimeout, "REQ_TIMEOUT"},
    {TransformStatus::kInvalid, "INVALID"},
    {TransformStatus::kDisabled, "DISABLED"},
    {TransformStatus::kUnknown, "UNKNOWN"},
}};

}  // namespace

std::string_view ToString(TransformStatus status) {
  for (const auto& [value, name] : kNames) {
    if (value == status) return name;
  }
  return "UNKNOWN";
}

bool ParseTransformStatus(std::string_view text, TransformStatus* status) {
  constexpr std::string_view kToolPrefix = "TOOL_";
  if (text.substr(0, kToolPrefix.size()) == kToolPrefix) text.remove_prefix(kToolPrefix.size());
  for (const auto& [value, name] : kNames) {
    if (name == text) {
      *status = value;
      return true;
    }
  }
  return false;
}

}  // namespace emtrust
