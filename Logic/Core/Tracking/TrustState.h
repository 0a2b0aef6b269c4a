#pragma once

namespace emtrust {

// Trust in one EM sample (ARCHITECTURE §1; CORRECTED is set by the vision-based correction).
enum class TrustState { kOk, kDistorted, kCorrected, kUnknown };
const char* ToString(TrustState state);  // "OK", "DISTORTED", "CORRECTED", "UNKNOWN"

}  // namespace emtrust
