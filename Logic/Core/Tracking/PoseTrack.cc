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

namespace {

// The ring's size is a power of two so that wrapping is a mask, not a division: lookups touch
// a few ring slots per EM sample.
std::size_t RingSize(std::size_t capacity) {
  std::size_t size = 2;
  while (size < capacity) size *= 2;
  return size;
}

}  // namespace

PoseTrack::PoseTrack(std::size_t capacity, double timeOffset_s)
    : ring_(RingSize(capacity)), mask_(ring_.size() - 1), timeOffset_s_(timeOffset_s) {}

const PoseTrack::Sample& PoseTrack::Nth(std::size_t index) const {
  return ring_[(begin_ + index) & mask_];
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
    begin_ = (begin_ + 1) & mask_;
    --count_;
  }
  ring_[(begin_ + count_) & mask_] =
      Sample{time_s, Eigen::Quaterniond(pose.linear()), pose.translation(), status};
  ++count_;
  return true;
}

std::size_t PoseTrack::FirstAfter(double time_s) const {
  // EM samples are looked up close to the newest optical sample: a few steps back from the end
  // usually find it; older queries fall back to bisection.
  std::size_t high = count_;
  for (int step = 0; step < 4 && high > 0; ++step) {
    if (Nth(high - 1).time_s <= time_s) return high;
    --high;
  }
  std::size_t low = 0;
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
    // Eigen's slerp takes the shorter arc (it flips one quaternion when their dot is negative).
    result.pose.linear() =
        earlier->rotation.slerp(fraction, later->rotation).normalized().toRotationMatrix();
    result.pose.translation() =
        (1.0 - fraction) * earlier->translation + fraction * later->translation;
    result.status = AlignStatus::kOk;
    return result;
  }
  if (result.gap_s <= maxGap_s) {
    result.pose.linear() = nearest->rotation.toRotationMatrix();
    result.pose.translation() = nearest->translation;
    result.status = AlignStatus::kOk;
    return result;
  }
  result.status = AlignStatus::kStale;
  return result;
}

}  // namespace emtrust
