#include "Simulation/World/FreehandScenario.h"

#include <cmath>
#include <vector>

#include "Simulation/World/ScenarioGeometry.h"

namespace emtrust::world {
namespace {

constexpr double kRodPeriod_s = 12.0;
constexpr double kPlatePeriod_s = 40.0;

// Each occluded body: hidden for `length_s` once every `period_s`.
struct Occlusion {
  OpticalBody body;
  double period_s;
  double length_s;
};
constexpr Occlusion kOcclusions[] = {{OpticalBody::kShaftBody, 9.0, 0.4},
                                     {OpticalBody::kLapBody, 11.0, 0.6},
                                     {OpticalBody::kTelescope, 11.0, 0.6},
                                     {OpticalBody::kTipBody, 7.0, 0.3}};

class FreehandScenario : public Scenario {
 public:
  FreehandScenario(const WorldConfig& config, Random& random, double duration_s)
      : config_(config), duration_s_(duration_s) {
    for (double& phase : phase_) phase = Uniform(random, 0.0, 2.0 * kPi);
    const int passes = int(duration_s / kRodPeriod_s) + 1;
    for (int i = 0; i < passes; ++i) {
      rodSide_.push_back(RandomDirection(random));
      rodAngle_.push_back(Uniform(random, 0.3, 1.4));
    }
  }

  SceneState At(double t) const override {
    SceneState scene;
    scene.shaftToEmTracker = Sweep(t);
    scene.steering = Steering{RadFromDeg(60.0) * std::sin(0.41 * t + phase_[5]),
                              RadFromDeg(40.0) * std::sin(0.27 * t + phase_[6])};
    scene.travel = TravelAt(RadFromDeg(60.0) * 0.41 * std::cos(0.41 * t + phase_[5]),
                            RadFromDeg(40.0) * 0.27 * std::cos(0.27 * t + phase_[6]));
    scene.telescope_rad = 0.6 * std::sin(0.15 * t + phase_[7]);
    const Eigen::Vector3d view(0.4 * std::sin(0.13 * t + phase_[8]),
                               0.4 * std::cos(0.11 * t + phase_[8]), 1.0);
    scene.lapBodyToTracker = LaparoscopeAt(config_, scene, view, 80.0 + 20.0 * std::sin(0.2 * t));
    scene.plate = std::fmod(t, kPlatePeriod_s) >= 0.5 * kPlatePeriod_s;
    AddRod(t, &scene);
    for (const Occlusion& occlusion : kOcclusions) {
      if (std::fmod(t + phase_[9], occlusion.period_s) < occlusion.length_s) {
        scene.visible[int(occlusion.body)] = false;
      }
    }
    return scene;
  }
  double duration_s() const override { return duration_s_; }

 private:
  Rigid3 Sweep(double t) const {
    const Eigen::Vector3d centre(300.0, 0.0, 0.0);
    Rigid3 pose = Rigid3::Identity();
    pose.translation() = centre + Eigen::Vector3d(40.0 * std::sin(0.31 * t + phase_[0]),
                                                  90.0 * std::sin(0.23 * t + phase_[1]),
                                                  80.0 * std::sin(0.17 * t + phase_[2]));
    pose.linear() =
        Eigen::AngleAxisd(0.5 * std::sin(0.29 * t + phase_[3]), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(0.4 * std::sin(0.37 * t + phase_[4]), Eigen::Vector3d::UnitY()) *
        ReferenceShaftRotation();
    return pose;
  }

  // The rod is in the field for the middle half of each pass, from 200 mm to 25 mm and back.
  void AddRod(double t, SceneState* scene) const {
    const std::size_t pass = std::size_t(t / kRodPeriod_s);
    const double phase = std::fmod(t, kRodPeriod_s) / kRodPeriod_s;
    if (pass >= rodSide_.size() || phase < 0.25 || phase > 0.75) return;
    const double distance_mm = 25.0 + 175.0 * std::abs(4.0 * (phase - 0.25) - 1.0);
    const Eigen::Vector3d axis = scene->shaftToEmTracker.linear().col(2);
    scene->rods.push_back(RodNear(config_, SensorMidpoint(config_, *scene), axis, rodSide_[pass],
                                  distance_mm, rodAngle_[pass]));
  }

  WorldConfig config_;
  double duration_s_;
  double phase_[10];
  std::vector<Eigen::Vector3d> rodSide_;
  std::vector<double> rodAngle_;
};

}  // namespace

std::unique_ptr<Scenario> MakeFreehandScenario(const WorldConfig& config, Random& random,
                                               std::optional<double> duration_s) {
  return std::make_unique<FreehandScenario>(config, random, duration_s.value_or(60.0));
}

}  // namespace emtrust::world
