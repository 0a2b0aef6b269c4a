#include "Core/Tracking/PoseTrack.h"

#include <cmath>
#include <limits>

namespace emtrust {

const char* ToString(AlignStatus status) {
  switch (status) {
    case AlignStatus::kOk:
      return "ok";
    case AlignStatus::kNoData:
      return "no data";
    case AlignStatus::kInvalid:
      return "not valid";
    case AlignStatus::kStale:
      return "stale";
  }
  return "unknown";
}

PoseTrack::PoseTrack(std::size_t capacity, double timeOffset_s)
    : ring_(capacity < 2 ? 2 : capacity), timeOffset_s_(timeOffset_s) {}

const PoseTrack::Sample& PoseTrack::Nth(std::size_t index) const {
  return ring_[(begin_ + index) % ring_.size()];
}

double PoseTrack::newestTime_s() const {
  return count_ == 0 ? -std::numeric_limits<double>::infinity() : Nth(count_ - 1).time_s;
}

bool PoseTrack::Add(double deviceTime_s, const Rigid3& pose, TransformStatus status) {
  const double time_s = deviceTime_s + timeOffset_s_;
  if (!std::isfinite(time_s) || time_s <= newestTime_s()) {
    ++rejectedOutOfOrder_;
    return false;
  }
  if (count_ == ring_.size()) {
    begin_ = (begin_ + 1) % ring_.size();
    --count_;
  }
  ring_[(begin_ + count_) % ring_.size()] = Sample{time_s, pose, status};
  ++count_;
  return true;
}

std::size_t PoseTrack::FirstAfter(double time_s) const {
  std::size_t low = 0;
  std::size_t high = count_;
  while (low < high) {
    const std::size_t middle = (low + high) / 2;
    if (Nth(middle).time_s <= time_s) {
      low = middle + 1;
    } else {
      high = middle;
    }
  }
  return low;
}

AlignedPose PoseTrack::At(double time_s, double maxGap_s) const {
  AlignedPose result;
  if (count_ == 0) return result;
  const std::size_t after = FirstAfter(time_s);
  const Sample* earlier = after > 0 ? &Nth(after - 1) : nullptr;
  const Sample* later = after < count_ ? &Nth(after) : nullptr;
  const Sample* nearest = earlier;
  if (nearest == nullptr ||
      (later != nullptr && later->time_s - time_s < time_s - earlier->time_s)) {
    nearest = later;
  }
  result.sampleStatus = nearest->status;
  result.gap_s = std::abs(nearest->time_s - time_s);
  if (!IsValid(nearest->status)) {
    result.status = AlignStatus::kInvalid;
    return result;
  }
  if (earlier != nullptr && later != nullptr && IsValid(earlier->status) &&
      IsValid(later->status) && later->time_s - earlier->time_s <= maxGap_s) {
    const double fraction = (time_s - earlier->time_s) / (later->time_s - earlier->time_s);
    result.pose = Interpolate(earlier->pose, later->pose, fraction);
    result.status = AlignStatus::kOk;
    return result;
  }
  if (result.gap_s <= maxGap_s) {
    result.pose = nearest->pose;
    result.status = AlignStatus::kOk;
    return result;
  }
  result.status = AlignStatus::kStale;
  return result;
}

}  // namespace emtrust
