#include "Simulation/World/StationScenario.h"

#include <algorithm>
#include <stdexcept>

namespace emtrust::world {
namespace {

SceneState Between(const SceneState& from, const SceneState& to, double fraction) {
  const double s = fraction * fraction * (3.0 - 2.0 * fraction);  // zero speed at both ends
  SceneState scene;
  scene.shaftToEmTracker = Interpolate(from.shaftToEmTracker, to.shaftToEmTracker, s);
  scene.lapBodyToTracker = Interpolate(from.lapBodyToTracker, to.lapBodyToTracker, s);
  scene.steering.a_rad = from.steering.a_rad + s * (to.steering.a_rad - from.steering.a_rad);
  scene.steering.b_rad = from.steering.b_rad + s * (to.steering.b_rad - from.steering.b_rad);
  scene.travel = to.travel;  // the move's own (StationScenario sets it on `to`)
  scene.telescope_rad = from.telescope_rad + s * (to.telescope_rad - from.telescope_rad);
  return scene;
}

}  // namespace

StationScenario::StationScenario(std::vector<Station> stations, double move_s, bool recordMoves,
                                 std::optional<double> duration_s)
    : stations_(std::move(stations)), recordMoves_(recordMoves) {
  if (stations_.empty()) throw std::invalid_argument("StationScenario: no stations");
  // Each station is held with the wheels as the move to it left them.
  for (std::size_t i = 1; i < stations_.size(); ++i) {
    SceneState& to = stations_[i].scene;
    const SceneState& from = stations_[i - 1].scene;
    to.travel = TravelOfMove(from.steering, to.steering, from.travel);
  }
  double natural_s = move_s * double(stations_.size() - 1);
  for (const Station& station : stations_) natural_s += station.hold_s;
  hold_scale_ = duration_s ? *duration_s / natural_s : 1.0;
  move_s_ = move_s * hold_scale_;
  double start_s = 0.0;
  for (const Station& station : stations_) {
    holdStart_s_.push_back(start_s);
    start_s += station.hold_s * hold_scale_ + move_s_;
  }
  duration_s_ = start_s - move_s_;
}

SceneState StationScenario::At(double time_s) const {
  const auto next = std::upper_bound(holdStart_s_.begin(), holdStart_s_.end(), time_s);
  const std::size_t i =
      next == holdStart_s_.begin() ? 0 : std::size_t(next - holdStart_s_.begin()) - 1;
  const double since_s = time_s - holdStart_s_[i];
  const double hold_s = stations_[i].hold_s * hold_scale_;
  if (since_s <= hold_s || i + 1 == stations_.size()) return stations_[i].scene;
  SceneState scene = Between(stations_[i].scene, stations_[i + 1].scene,
                             std::min(1.0, (since_s - hold_s) / move_s_));
  scene.recording = recordMoves_;
  scene.visible = stations_[i].visibleWhileLeaving;
  return scene;
}

}  // namespace emtrust::world
