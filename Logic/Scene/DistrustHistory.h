#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "Core/Tracking/TrustState.h"

namespace emtrust {

// One update of the trust state, as a plot draws it: distrust values NaN where not known
// (UNKNOWN samples, a CORRECTED announcement), the true tip error NaN without ground truth.
struct DistrustSample {
  double time_s = 0.0;
  TrustState state = TrustState::kUnknown;
  double distrust = std::numeric_limits<double>::quiet_NaN();
  double translation_mm = std::numeric_limits<double>::quiet_NaN();
  double rotation_deg = std::numeric_limits<double>::quiet_NaN();
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();
  double tipFusedSigma_mm = std::numeric_limits<double>::quiet_NaN();
  double tipError_mm = std::numeric_limits<double>::quiet_NaN();
};

// Every update of the state in a fixed ring, allocated once, so that a reader on another thread
// gets each sample once, however rarely it reads (within the ring's length), and the writer
// never allocates. Not thread-safe by itself: SceneModel guards it.
class DistrustHistory {
 public:
  explicit DistrustHistory(std::size_t capacity = 16384);

  void Append(const DistrustSample& sample);
  // Appends to `out` the samples after `*cursor` (0 for all kept) and moves the cursor past the
  // newest. Returns how many were lost because the reader fell more than the ring behind.
  std::uint64_t ReadSince(std::uint64_t* cursor, std::vector<DistrustSample>* out) const;
  std::uint64_t appended() const { return appended_; }

 private:
  std::vector<DistrustSample> ring_;
  std::uint64_t appended_ = 0;  // cursor value after the newest sample
};

}  // namespace emtrust
