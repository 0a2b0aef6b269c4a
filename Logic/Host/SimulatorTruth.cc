#include "Host/SimulatorTruth.h"

#include <algorithm>
#include <cmath>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"

namespace emtrust {

namespace {
constexpr double kSameSample_s = 1e-4;
}

TruthBuffer::TruthBuffer(std::size_t capacity) : ring_(std::max<std::size_t>(capacity, 1)) {}

void TruthBuffer::Add(double time_s, const Rigid3& tipTrueToTracker) {
  std::lock_guard<std::mutex> lock(mutex_);
  ring_[added_ % ring_.size()] = {time_s, tipTrueToTracker};
  ++added_;
}

bool TruthBuffer::At(double time_s, Rigid3* tipTrueToTracker) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t count = std::min<std::uint64_t>(added_, ring_.size());
  const std::uint64_t oldest = added_ - count;
  // Binary search over the kept samples, which are in time order.
  std::uint64_t low = oldest;
  std::uint64_t high = added_;
  while (low < high) {
    const std::uint64_t middle = low + (high - low) / 2;
    if (ring_[middle % ring_.size()].time_s < time_s - kSameSample_s) {
      low = middle + 1;
    } else {
      high = middle;
    }
  }
  if (low == added_) return false;
  const Sample& sample = ring_[low % ring_.size()];
  if (std::abs(sample.time_s - time_s) > kSameSample_s) return false;
  *tipTrueToTracker = sample.tipTrueToTracker;
  return true;
}

void TruthSink::SetTransform(std::string_view name, const Rigid3& transform, double time_s) {
  inner_->SetTransform(name, transform, time_s);
  Rigid3 truth;
  if (name != outputs::kTipToTracker || !truth_->At(time_s, &truth)) return;
  inner_->SetTransform(scene::kTipTrueToTracker, truth, time_s);
  inner_->SetScalar(scene::kTipError, (transform.translation() - truth.translation()).norm(),
                    time_s);
}

void TruthSink::SetScalar(std::string_view name, double value, double time_s) {
  inner_->SetScalar(name, value, time_s);
}

void TruthSink::SetState(TrustState state, std::string_view reason, double time_s) {
  inner_->SetState(state, reason, time_s);
}

void TruthSink::SetImage(std::string_view name, const SceneImage& image) {
  inner_->SetImage(name, image);
}

}  // namespace emtrust
