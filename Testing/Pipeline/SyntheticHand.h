#pragma once

#include <functional>
#include <vector>

#include "IGTL/Messages.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {

// A transducer moved by a synthetic hand through held poses, measured by both trackers of a
// SyntheticSetup with the paper's noise: the optical bodies at 60 Hz, the shaft sensor at 40 Hz,
// sent as TRANSFORM messages in time order.
class SyntheticHand {
 public:
  struct Hold {
    Rigid3 shaftToEmTracker;
    double hold_s;
  };
  using Send = std::function<void(const TransformMessage&)>;

  explicit SyntheticHand(std::uint64_t seed);

  // The holds one after another, `move_s` between two (SLERP, eased in and out), from `start_s`;
  // returns the time after the last hold.
  double Play(const std::vector<Hold>& holds, double move_s, double start_s, const Send& send);
  // Any motion, from `from_s` to `to_s`.
  void Follow(const std::function<Rigid3(double)>& shaftToEmTracker, double from_s, double to_s,
              const Send& send);

  Random random;
  SyntheticSetup setup;
};

}  // namespace emtrust::testing
