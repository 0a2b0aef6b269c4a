#include "Pipeline/SyntheticHand.h"

#include <cmath>

#include "Pipeline/RecordingDetector.h"

namespace emtrust::testing {
namespace {

constexpr double kOpticalRate_Hz = 60.0;
constexpr double kEmRate_Hz = 40.0;

}  // namespace

SyntheticHand::SyntheticHand(std::uint64_t seed)
    : random(seed), setup(SyntheticSetup::Make(random)) {}

void SyntheticHand::Follow(const std::function<Rigid3(double)>& shaftToEmTracker, double from_s,
                           double to_s, const Send& send) {
  long optical = long(std::ceil(from_s * kOpticalRate_Hz));
  long em = long(std::ceil(from_s * kEmRate_Hz));
  while (true) {
    const double opticalTime_s = optical / kOpticalRate_Hz, emTime_s = em / kEmRate_Hz;
    const double time_s = std::min(opticalTime_s, emTime_s);
    if (time_s >= to_s) return;
    const HandEyeStation truth = setup.TrueStation(shaftToEmTracker(time_s));
    if (opticalTime_s <= emTime_s) {
      send({names::kShaftBodyToTracker,
            Perturb(random, truth.shaftBodyToTracker, setup.opticalNoise), time_s});
      send({names::kEmBodyToTracker, Perturb(random, truth.emBodyToTracker, setup.opticalNoise),
            time_s});
      ++optical;
    } else {
      send({names::kShaftToEmTracker, Perturb(random, truth.shaftToEmTracker, setup.emNoise),
            time_s});
      ++em;
    }
  }
}

double SyntheticHand::Play(const std::vector<Hold>& holds, double move_s, double start_s,
                           const Send& send) {
  double time_s = start_s;
  for (std::size_t i = 0; i < holds.size(); ++i) {
    const Rigid3 held = holds[i].shaftToEmTracker;
    Follow([&](double) { return held; }, time_s, time_s + holds[i].hold_s, send);
    time_s += holds[i].hold_s;
    if (i + 1 == holds.size()) break;
    const Rigid3 next = holds[i + 1].shaftToEmTracker;
    const double moveStart_s = time_s;
    Follow(
        [&](double t) {
          const double f = (t - moveStart_s) / move_s;
          return Interpolate(held, next, f * f * (3.0 - 2.0 * f));
        },
        time_s, time_s + move_s, send);
    time_s += move_s;
  }
  return time_s;
}

}  // namespace emtrust::testing
