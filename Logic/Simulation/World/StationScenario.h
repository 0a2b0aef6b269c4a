#pragma once

#include <array>
#include <optional>
#include <vector>

#include "Simulation/World/Scenario.h"

namespace emtrust::world {

// One held pose of a scripted session.
struct Station {
  SceneState scene;
  double hold_s = 1.0;
  // The optical bodies seen during the move to the next station: a hand or an instrument may
  // block the line of sight while the operator repositions.
  std::array<bool, kOpticalBodyCount> visibleWhileLeaving{true, true, true, true, true};
};

// A session of held stations joined by smooth moves (smoothstep in time, SLERP in rotation).
// During a move there is no metal and no calibration cylinder, and the recorder runs only when
// `recordMoves` is set: calibrations record the stations, not the moves between them.
class StationScenario : public Scenario {
 public:
  // Throws std::invalid_argument without stations; `duration_s` rescales all holds and moves.
  StationScenario(std::vector<Station> stations, double move_s, bool recordMoves,
                  std::optional<double> duration_s);

  SceneState At(double time_s) const override;
  double duration_s() const override { return duration_s_; }

 private:
  std::vector<Station> stations_;
  std::vector<double> holdStart_s_;  // scaled
  double hold_scale_ = 1.0;
  double move_s_ = 0.0;  // scaled
  bool recordMoves_ = false;
  double duration_s_ = 0.0;
};

}  // namespace emtrust::world
