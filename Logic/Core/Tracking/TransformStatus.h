#pragma once

#include <string_view>

namespace emtrust {

// Validity of one tracked transform, as PLUS records it in `<Name>TransformStatus` fields
// (the strings are PLUS's, without its "TOOL_" prefix).
enum class TransformStatus {
  kOk,
  kMissing,
  kOutOfView,
  kOutOfVolume,
  kSwitch1On,
  kSwitch2On,
  kSwitch3On,
  kRequestTimeout,
  kInvalid,
  kDisabled,
  kUnknown,
};

// "OK", "MISSING", "OUT_OF_VIEW", "OUT_OF_VOLUME", "SWITCH1_ON", "SWITCH2_ON", "SWITCH3_ON",
// "REQ_TIMEOUT", "INVALID", "DISABLED", "UNKNOWN".
std::string_view ToString(TransformStatus status);

// Parses the strings above, also with PLUS's older "TOOL_" prefix; false for anything else.
bool ParseTransformStatus(std::string_view text, TransformStatus* status);

// PLUS treats the switch states as valid poses (a button on a tracked tool was pressed).
inline bool IsValid(TransformStatus status) {
  return status == TransformStatus::kOk || status == TransformStatus::kSwitch1On ||
         status == TransformStatus::kSwitch2On || status == TransformStatus::kSwitch3On;
}

}  // namespace emtrust
