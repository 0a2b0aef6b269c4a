#include "Scene/DistrustHistory.h"

#include <algorithm>

namespace emtrust {

DistrustHistory::DistrustHistory(std::size_t capacity)
    : ring_(std::max<std::size_t>(capacity, 1)) {}

void DistrustHistory::Append(const DistrustSample& sample) {
  ring_[appended_ % ring_.size()] = sample;
  ++appended_;
}

std::uint64_t DistrustHistory::ReadSince(std::uint64_t* cursor,
                                         std::vector<DistrustSample>* out) const {
  const std::uint64_t oldest = appended_ > ring_.size() ? appended_ - ring_.size() : 0;
  const std::uint64_t from = std::max(std::min(*cursor, appended_), oldest);
  const std::uint64_t lost = from - std::min(*cursor, from);
  for (std::uint64_t i = from; i < appended_; ++i) out->push_back(ring_[i % ring_.size()]);
  *cursor = appended_;
  return lost;
}

}  // namespace emtrust
