#include "Report/TruthTrack.h"

#include <algorithm>
#include <cmath>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

// A status's time is its sample's send stamp plus the EM offset to a microsecond (its JSON keeps
// six decimals); EM samples are 25 ms apart.
constexpr double kSameTime_s = 1e-4;

}  // namespace

TruthTrack::TruthTrack(const Sequence& truth, double emTimeOffset_s, const std::string& source) {
  samples_.reserve(truth.frames().size());
  for (const SequenceFrame& frame : truth.frames()) {
    const SequenceTransform* tip = FindTransform(frame, "TipTrueToTracker");
    if (tip == nullptr || !IsValid(tip->status) || !tip->matrix.allFinite()) {
      throw InputError(source, "TipTrueToTracker", "a valid transform in every frame",
                       "frame at " + std::to_string(frame.timestamp_s) + " s without one");
    }
    const std::string* distortion = FindField(frame.fields, "Distortion");
    samples_.push_back(TruthSample{frame.timestamp_s + emTimeOffset_s,
                                   tip->matrix.topRightCorner<3, 1>(),
                                   distortion != nullptr ? *distortion : "all"});
  }
  std::stable_sort(samples_.begin(), samples_.end(),
                   [](const TruthSample& a, const TruthSample& b) { return a.time_s < b.time_s; });
}

const TruthSample* TruthTrack::SampleAt(double time_s) const {
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), time_s - kSameTime_s,
                       [](const TruthSample& sample, double t) { return sample.time_s < t; });
  if (after == samples_.end() || after->time_s > time_s + kSameTime_s) return nullptr;
  return &*after;
}

std::optional<Eigen::Vector3d> TruthTrack::TipAt(double time_s, double maxGap_s) const {
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), time_s,
                       [](const TruthSample& sample, double t) { return sample.time_s < t; });
  if (after == samples_.end()) return std::nullopt;
  if (after->time_s == time_s) return after->tipTrue_mm;
  if (after == samples_.begin()) return std::nullopt;
  const TruthSample& before = *(after - 1);
  const double gap_s = after->time_s - before.time_s;
  if (gap_s > maxGap_s) return std::nullopt;
  const double fraction = (time_s - before.time_s) / gap_s;
  return before.tipTrue_mm + fraction * (after->tipTrue_mm - before.tipTrue_mm);
}

}  // namespace emtrust
