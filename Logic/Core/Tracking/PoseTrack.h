#pragma once

#include <cstddef>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Core/Tracking/TransformStatus.h"

namespace emtrust {

// A pose looked up at a given time.
enum class AlignStatus {
  kOk,       // interpolated between two valid samples, or the nearest one within the gap
  kNoData,   // nothing recorded yet
  kInvalid,  // the sample nearest in time carries a non-valid status (INVALID, MISSING, ...)
  kStale,    // no valid sample within the allowed gap
};
const char* ToString(AlignStatus status);

struct AlignedPose {
  AlignStatus status = AlignStatus::kNoData;
  Rigid3 pose = Rigid3::Identity();
  TransformStatus sampleStatus = TransformStatus::kUnknown;  // of the nearest sample
  double gap_s = 0.0;  // time from the query to the nearest sample used (or found)
  bool ok() const { return status == AlignStatus::kOk; }
};

// The recent history of one tracked transform, for looking it up at another stream's sample
// times (ARCHITECTURE §2: optical poses interpolated at the EM sample time). Samples are kept in
// a fixed ring allocated once, so adding and looking up allocate nothing.
class PoseTrack {
 public:
  // Keeps at least `capacity` samples (rounded up to a power of two).
  // `timeOffset_s` is the device's PLUS LocalTimeOffsetSec: it is added to every timestamp
  // given to Add(), as PLUS does, so that lookups use the common time base.
  explicit PoseTrack(std::size_t capacity = 512, double timeOffset_s = 0.0);

  // Appends a sample. Samples must come in time order; an older or equal timestamp is
  // rejected (returns false) and counted, and the history is left as it was.
  bool Add(double deviceTime_s, const Rigid3& pose, TransformStatus status);

  // The pose at `time_s` (common time base): SLERP/linear between the two valid samples that
  // bracket it when they are at most `maxGap_s` apart; otherwise the nearest valid sample when
  // it is at most `maxGap_s` away. Never extrapolates beyond `maxGap_s`.
  AlignedPose At(double time_s, double maxGap_s) const;

  std::size_t size() const { return count_; }
  std::size_t rejectedOutOfOrder() const { return rejectedOutOfOrder_; }
  double newestTime_s() const;  // common time base; −∞ when empty
  void Clear() { count_ = 0; }

 private:
  // Rotations are kept as quaternions, converted once on Add, so that a lookup's SLERP does
  // not convert two matrices per call.
  struct Sample {
    double time_s;
    Eigen::Quaterniond rotation;
    Eigen::Vector3d translation;
    TransformStatus status;
  };
  const Sample& Nth(std::size_t index) const;   // 0 = oldest kept
  std::size_t FirstAfter(double time_s) const;  // index of the first sample later than time_s

  std::vector<Sample> ring_;
  std::size_t mask_;
  std::size_t begin_ = 0;
  std::size_t count_ = 0;
  double timeOffset_s_;
  std::size_t rejectedOutOfOrder_ = 0;
};

}  // namespace emtrust
