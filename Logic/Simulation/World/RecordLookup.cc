#include "Simulation/World/RecordLookup.h"

namespace emtrust::world {
namespace {

template <typename Sample, typename PoseOf>
TrackedPose At(const std::vector<Sample>& samples, double time_s, std::size_t* next,
               PoseOf poseOf) {
  // A time before the cursor (the caller went back) restarts the walk.
  if (*next > 0 && *next <= samples.size() && samples[*next - 1].time_s > time_s) *next = 0;
  while (*next < samples.size() && samples[*next].time_s <= time_s) ++*next;
  if (*next == 0 || *next == samples.size()) return TrackedPose{Rigid3::Identity(), false};
  const Sample& before = samples[*next - 1];
  const Sample& after = samples[*next];
  const TrackedPose& a = poseOf(before);
  const TrackedPose& b = poseOf(after);
  if (!a.valid || !b.valid) return TrackedPose{Rigid3::Identity(), false};
  const double fraction = (time_s - before.time_s) / (after.time_s - before.time_s);
  return TrackedPose{Interpolate(a.pose, b.pose, fraction), true};
}

}  // namespace

TrackedPose RecordLookup::Optical(double time_s, OpticalBody body) {
  return At(record_.optical, time_s, &nextOptical_,
            [body](const OpticalSample& s) -> const TrackedPose& { return s.bodies[int(body)]; });
}

TrackedPose RecordLookup::Shaft(double time_s) {
  return At(record_.em, time_s, &nextEm_,
            [](const EmSample& s) -> const TrackedPose& { return s.shaft; });
}

TrackedPose RecordLookup::Tip(double time_s) {
  return At(record_.em, time_s, &nextEm_,
            [](const EmSample& s) -> const TrackedPose& { return s.tip; });
}

}  // namespace emtrust::world
