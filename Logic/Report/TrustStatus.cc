#include "Report/TrustStatus.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

namespace emtrust {
namespace {

using Json = nlohmann::json;

// A number, or NaN for null; false (with `error`) for anything else or a missing key.
bool ReadNumber(const Json& object, const char* key, double* value, std::string* error) {
  const auto field = object.find(key);
  if (field != object.end() && field->is_null()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (field == object.end() || !field->is_number()) {
    *error = std::string("EMTrustStatus field ") + key + ": expected a number or null";
    return false;
  }
  *value = field->get<double>();
  return true;
}

}  // namespace

bool ParseTrustState(std::string_view text, TrustState* state) {
  // Spelled here rather than through ToString, so that the fuzz target needs no tracking code.
  constexpr std::pair<const char*, TrustState> kNames[] = {{"OK", TrustState::kOk},
                                                           {"DISTORTED", TrustState::kDistorted},
                                                           {"CORRECTED", TrustState::kCorrected},
                                                           {"UNKNOWN", TrustState::kUnknown}};
  for (const auto& [name, s] : kNames) {
    if (text == name) {
      *state = s;
      return true;
    }
  }
  return false;
}

std::optional<TrustStatus> ParseTrustStatus(std::string_view text, std::string* error) {
  const Json object = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!object.is_object()) {
    *error = "EMTrustStatus: expected one JSON object";
    return std::nullopt;
  }
  TrustStatus status;
  if (!ReadNumber(object, "Timestamp", &status.time_s, error) ||
      !ReadNumber(object, "Distrust", &status.distrust, error) ||
      !ReadNumber(object, "DistrustTranslation_mm", &status.translation_mm, error) ||
      !ReadNumber(object, "DistrustRotation_deg", &status.rotation_deg, error)) {
    return std::nullopt;
  }
  if (!std::isfinite(status.time_s)) {
    *error = "EMTrustStatus field Timestamp: expected a finite number of seconds";
    return std::nullopt;
  }
  const auto state = object.find("State");
  if (state == object.end() || !state->is_string() ||
      !ParseTrustState(state->get_ref<const std::string&>(), &status.state)) {
    *error = "EMTrustStatus field State: expected OK, DISTORTED, CORRECTED or UNKNOWN";
    return std::nullopt;
  }
  // Fields an older bridge did not send.
  for (const auto& [name, value] : {std::pair{"TipDistrust_mm", &status.tipDistrust_mm},
                                    std::pair{"TipFusedSigma_mm", &status.tipFusedSigma_mm}}) {
    if (object.contains(name) && !ReadNumber(object, name, value, error)) return std::nullopt;
  }
  const auto reason = object.find("Reason");
  if (reason != object.end() && reason->is_string()) status.reason = reason->get<std::string>();
  return status;
}

}  // namespace emtrust
