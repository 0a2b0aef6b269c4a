#pragma once

#include <memory>
#include <mutex>

#include "IGTL/Devices/ServePlan.h"

namespace emtrust {

// The plan a streamer serves by, replaceable while it streams: UpdateTransform of a definition
// that a served chain goes through builds a new plan and puts it here, and the streamer takes
// the current plan before each sample, so a sample is sent wholly by the old plan or the new.
class ServePlanSlot {
 public:
  explicit ServePlanSlot(ServePlan plan)
      : plan_(std::make_shared<const ServePlan>(std::move(plan))) {}

  std::shared_ptr<const ServePlan> Current() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return plan_;
  }
  void Replace(ServePlan plan) {
    auto next = std::make_shared<const ServePlan>(std::move(plan));
    std::lock_guard<std::mutex> lock(mutex_);
    plan_ = std::move(next);
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const ServePlan> plan_;
};

}  // namespace emtrust
