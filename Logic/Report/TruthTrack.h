#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "IO/Sequence/Sequence.h"

namespace emtrust {

// The simulator's truth of one EM sample, on the bridge's time base.
struct TruthSample {
  double time_s = 0.0;
  Eigen::Vector3d tipTrue_mm = Eigen::Vector3d::Zero();  // TipTrueToTracker's origin
  std::string distortion;                                // "none", "static", "dynamic"
};

// The ground truth `emtrust devices --truth` recorded: one frame per EM sample, stamped as its
// messages were sent. The bridge publishes that sample's results at the stamp plus the EM
// device's LocalTimeOffsetSec, so the track is shifted by `emTimeOffset_s` to match them.
class TruthTrack {
 public:
  // Throws InputError naming `source` for a frame without a valid TipTrueToTracker.
  TruthTrack(const Sequence& truth, double emTimeOffset_s, const std::string& source);

  // The sample published at `time_s` (within 0.1 ms), or nullptr.
  const TruthSample* SampleAt(double time_s) const;
  // The true tip at any time between two samples at most `maxGap_s` apart, linearly
  // interpolated; nullopt outside.
  std::optional<Eigen::Vector3d> TipAt(double time_s, double maxGap_s = 0.1) const;
  std::size_t size() const { return samples_.size(); }

 private:
  std::vector<TruthSample> samples_;  // by time
};

}  // namespace emtrust
