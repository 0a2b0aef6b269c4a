#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "Core/Tracking/TrustState.h"

namespace emtrust {

// One EMTrustStatus as `emtrust run` sends it (README "emtrust run"): the state of an EM sample
// (or of a laparoscope frame the vision-based correction corrected) and its distrust; a distrust
// the sender did not know (JSON null) is NaN.
struct TrustStatus {
  double time_s = 0.0;
  TrustState state = TrustState::kUnknown;
  double distrust = 0.0;
  double translation_mm = 0.0;
  double rotation_deg = 0.0;
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();  // absent: not known
  double tipFusedSigma_mm = std::numeric_limits<double>::quiet_NaN();
  std::string reason;
};

// Reads the JSON text of an EMTrustStatus STRING. On text that is not such an object, nullopt and
// `error` says which field is wrong and what was expected.
std::optional<TrustStatus> ParseTrustStatus(std::string_view text, std::string* error);

// "OK", "DISTORTED", "CORRECTED", "UNKNOWN" back to the state; false for anything else.
bool ParseTrustState(std::string_view text, TrustState* state);

}  // namespace emtrust
