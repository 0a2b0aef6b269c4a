#include "Simulation/World/RandomPosesScenario.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "Simulation/World/CalibrationScenarios.h"
#include "Simulation/World/ScenarioGeometry.h"

namespace emtrust::world {
namespace {

// Each station is held kHold_s and recorded only from kLead_s after it starts to kTrail_s before
// it ends: a recorded frame holds each optical body as the optical tracker had it at the frame's
// timestamp, which is the EM sample's, 31 ms after it truly was (the EM tracker's latency less
// the optical one's, as PLUS records raw streams); that instant must still be in the hold. The
// jump to the next station, unrecorded, is longer than the distrust monitor's pose gap (0.1 s),
// so that no optical pose is interpolated across it: a gap, as a dropped connection or a cut
// replay leaves. (Recorded, a jump of 300 mm in tens of milliseconds is faster than any hand,
// and the trackers' few milliseconds of time alignment put the optical shaft far off.)
constexpr double kHold_s = 0.14;
constexpr double kLead_s = 0.005;
constexpr double kTrail_s = 0.04;
constexpr double kJump_s = 0.12;
constexpr double kPeriod_s = kHold_s + kJump_s;
constexpr int kDefaultStations = 400;

void AddMetal(Random& random, const WorldConfig& config, SceneState* scene) {
  const ProtocolMetal metal = PaperScaleMetal();
  const double kind = Uniform(random, 0.0, 3.0);
  if (kind < 1.0) return;
  if (kind < 2.0) {
    scene->plate = true;
    scene->plateRaise_mm = Uniform(random, 0.0, metal.plateRaise_mm);
    return;
  }
  const Eigen::Vector3d axis = scene->shaftToEmTracker.linear().col(2);
  const Eigen::Vector3d along = Uniform(random, metal.rodAlongMin_mm, metal.rodAlongMax_mm) * axis;
  scene->rods = {RodNear(config, SensorMidpoint(config, *scene) + along, axis,
                         RandomDirection(random), Uniform(random, metal.rodMin_mm, metal.rodMax_mm),
                         Uniform(random, 0.3, 1.4))};
}

class RandomPosesScenario : public Scenario {
 public:
  RandomPosesScenario(const WorldConfig& config, Random& random, int count) {
    for (int i = 0; i < count; ++i) {
      SceneState scene;
      scene.shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(45.0));
      scene.steering = Steering{RadFromDeg(Uniform(random, -60.0, 60.0)),
                                RadFromDeg(Uniform(random, -60.0, 60.0))};
      // The wheels came from wherever they were: either sense, for the cable's slack.
      scene.travel = {Uniform(random, 0.0, 1.0) < 0.5 ? -1.0 : 1.0,
                      Uniform(random, 0.0, 1.0) < 0.5 ? -1.0 : 1.0};
      Eigen::Vector3d direction = RandomDirection(random);
      direction.z() = std::abs(direction.z()) + 0.5;
      scene.lapBodyToTracker = LaparoscopeAt(config, scene, direction, Uniform(random, 50, 100));
      AddMetal(random, config, &scene);
      stations_.push_back(scene);
    }
  }

  SceneState At(double time_s) const override {
    const double clamped_s = std::clamp(time_s, 0.0, duration_s());
    const std::size_t i = std::min(stations_.size() - 1, std::size_t(clamped_s / kPeriod_s));
    const double since_s = clamped_s - double(i) * kPeriod_s;
    SceneState scene = stations_[i];
    scene.recording = since_s >= kLead_s && since_s <= kHold_s - kTrail_s;
    if (since_s <= kHold_s || i + 1 == stations_.size()) return scene;
    // The jump itself, unrecorded and without metal: straight to the next pose.
    const double s = (since_s - kHold_s) / kJump_s;
    const SceneState& next = stations_[i + 1];
    SceneState moving;
    moving.recording = false;
    moving.shaftToEmTracker = Interpolate(scene.shaftToEmTracker, next.shaftToEmTracker, s);
    moving.lapBodyToTracker = Interpolate(scene.lapBodyToTracker, next.lapBodyToTracker, s);
    moving.steering = {scene.steering.a_rad + s * (next.steering.a_rad - scene.steering.a_rad),
                       scene.steering.b_rad + s * (next.steering.b_rad - scene.steering.b_rad)};
    moving.travel = next.travel;
    return moving;
  }
  double duration_s() const override { return double(stations_.size() - 1) * kPeriod_s + kHold_s; }

 private:
  std::vector<SceneState> stations_;
};

}  // namespace

std::unique_ptr<Scenario> MakeRandomPosesScenario(const WorldConfig& config, Random& random,
                                                  std::optional<double> duration_s) {
  const int count =
      duration_s ? std::max(1, int(std::lround(*duration_s / kPeriod_s))) : kDefaultStations;
  return std::make_unique<RandomPosesScenario>(config, random, count);
}

}  // namespace emtrust::world
