#include "Simulation/World/CalibrationScenarios.h"

#include <cmath>

#include "Simulation/World/ScenarioGeometry.h"
#include "Simulation/World/StationScenario.h"

namespace emtrust::world {
namespace {

// The laparoscope somewhere above the volume looking at its centre: calibrations need it only
// to be somewhere.
Rigid3 ParkedLaparoscope(const WorldConfig& config, const SceneState& scene) {
  return LaparoscopeAt(config, scene, Eigen::Vector3d(0.3, 0.2, 1.0), 150.0);
}

// The calibration cylinder's sensor, `radius_mm` off the tip axis at `axial_mm` along it, with
// the cylinder turned by `angle_rad` about the axis and, when `flipped`, turned end for end
// (half a turn about a line across the axis).
Rigid3 CylinderToTip(const WorldConfig& config, double angle_rad, bool flipped) {
  constexpr double kRadius_mm = 9.0;
  Rigid3 sensorInCylinder = Rigid3::Identity();
  sensorInCylinder.translation() = Eigen::Vector3d(kRadius_mm, 0.0, flipped ? -15.0 : 15.0);
  if (flipped)
    sensorInCylinder.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).matrix();
  Rigid3 turn = Rigid3::Identity();
  turn.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The cylinder sits on the rigid tip 20 mm beyond the bending section's end.
  Rigid3 onTip = Rigid3::Identity();
  onTip.translation() = Eigen::Vector3d(0.0, 0.0, 20.0);
  return config.transducer.tipToBendEnd.inverse() * onTip * turn * sensorInCylinder;
}

class TipAxisScenario : public Scenario {
 public:
  TipAxisScenario(const WorldConfig& config, Random& random, std::optional<double> duration_s)
      : config_(config), scale_(duration_s ? *duration_s / kNatural_s : 1.0) {
    still_.shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(30.0));
    still_.lapBodyToTracker = ParkedLaparoscope(config, still_);
  }

  SceneState At(double time_s) const override {
    SceneState scene = still_;
    const double t = time_s / scale_;
    const bool flipped = t >= kTurn_s + kFlip_s;
    const double turnTime_s = flipped ? t - kTurn_s - kFlip_s : t;
    scene.recording = flipped || t <= kTurn_s;
    const double angle = 2.0 * kPi * std::min(1.0, turnTime_s / kTurn_s);
    scene.cylinderToTip = CylinderToTip(config_, angle, flipped);
    return scene;
  }
  double duration_s() const override { return kNatural_s * scale_; }

 private:
  static constexpr double kTurn_s = 4.0;
  static constexpr double kFlip_s = 1.0;
  static constexpr double kNatural_s = 2.0 * kTurn_s + kFlip_s;
  WorldConfig config_;
  double scale_;
  SceneState still_;
};

// The bending calibration: the transducer held still in a clean field while both steering wheels
// are turned through ±70° on a Lissajous path (3 and 4 cycles), every combination of the two
// bendings visited, as an operator sweeps the tip through its range.
class BendingSweepScenario : public Scenario {
 public:
  BendingSweepScenario(const WorldConfig& config, Random& random, std::optional<double> duration_s)
      : scale_(duration_s ? *duration_s / kNatural_s : 1.0) {
    still_.shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(30.0));
    still_.lapBodyToTracker = ParkedLaparoscope(config, still_);
  }

  SceneState At(double time_s) const override {
    SceneState scene = still_;
    const double phase = 2.0 * kPi * time_s / (scale_ * kNatural_s);
    scene.steering =
        Steering{kSweep_rad * std::sin(3.0 * phase), kSweep_rad * std::sin(4.0 * phase + 0.5)};
    const double phaseRate = 2.0 * kPi / (scale_ * kNatural_s);
    scene.travel = TravelAt(kSweep_rad * 3.0 * phaseRate * std::cos(3.0 * phase),
                            kSweep_rad * 4.0 * phaseRate * std::cos(4.0 * phase + 0.5));
    return scene;
  }
  double duration_s() const override { return kNatural_s * scale_; }

 private:
  static constexpr double kNatural_s = 30.0;
  static constexpr double kSweep_rad = 70.0 * kPi / 180.0;
  double scale_;
  SceneState still_;
};

// A rod's offset along the shaft's axis. A fixed offset draws nothing, so that the mild
// protocol's motion and metal are those it always had for a given seed.
double RodOffsetAlongAxis(Random& random, const ProtocolMetal& metal) {
  if (metal.rodAlongMax_mm <= metal.rodAlongMin_mm) return metal.rodAlongMin_mm;
  return Uniform(random, metal.rodAlongMin_mm, metal.rodAlongMax_mm);
}

}  // namespace

ProtocolMetal PaperScaleMetal() {
  ProtocolMetal metal;
  metal.plateRaise_mm = 80.0;
  metal.rodMin_mm = 12.0;
  metal.rodMax_mm = 30.0;
  metal.rodAlongMin_mm = -25.0;
  metal.rodAlongMax_mm = 25.0;
  return metal;
}

ProtocolMetal MildMetal() { return ProtocolMetal{}; }

std::unique_ptr<Scenario> MakeHandEyeScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s) {
  std::vector<Station> stations;
  for (int i = 0; i < 24; ++i) {
    Station station;
    station.hold_s = 0.5;
    station.scene.shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(60.0));
    station.scene.lapBodyToTracker = ParkedLaparoscope(config, station.scene);
    stations.push_back(station);
  }
  return std::make_unique<StationScenario>(std::move(stations), 1.0, false, duration_s);
}

std::unique_ptr<Scenario> MakeTipAxisScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s) {
  return std::make_unique<TipAxisScenario>(config, random, duration_s);
}

std::unique_ptr<Scenario> MakeBendingScenario(const WorldConfig& config, Random& random,
                                              std::optional<double> duration_s) {
  return std::make_unique<BendingSweepScenario>(config, random, duration_s);
}

std::unique_ptr<Scenario> MakePaperProtocolScenario(const WorldConfig& config, Random& random,
                                                    std::optional<double> duration_s,
                                                    const ProtocolMetal& metal) {
  std::vector<Station> stations;
  for (int pose = 0; pose < 6; ++pose) {
    SceneState transducer;
    transducer.shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(45.0));
    transducer.steering = Steering{RadFromDeg(Uniform(random, -60.0, 60.0)),
                                   RadFromDeg(Uniform(random, -60.0, 60.0))};
    const Eigen::Vector3d axis = transducer.shaftToEmTracker.linear().col(2);
    const Eigen::Vector3d midpoint = SensorMidpoint(config, transducer);
    for (int view = 0; view < 5; ++view) {
      SceneState scene = transducer;
      Eigen::Vector3d direction = RandomDirection(random);
      direction.z() = std::abs(direction.z()) + 0.5;
      scene.telescope_rad = Uniform(random, -0.6, 0.6);
      scene.lapBodyToTracker = LaparoscopeAt(config, scene, direction, Uniform(random, 50, 100));
      Station station{scene, 0.5};
      stations.push_back(station);
      station.scene.plate = true;
      station.scene.plateRaise_mm = metal.plateRaise_mm;
      stations.push_back(station);
      station.scene.plate = false;
      station.scene.plateRaise_mm = 0.0;
      for (int placement = 0; placement < 5; ++placement) {
        const Eigen::Vector3d along = RodOffsetAlongAxis(random, metal) * axis;
        station.scene.rods = {RodNear(config, midpoint + along, axis, RandomDirection(random),
                                      Uniform(random, metal.rodMin_mm, metal.rodMax_mm),
                                      Uniform(random, 0.3, 1.4))};
        stations.push_back(station);
      }
    }
    // Repositioning the transducer, the operator's hand hides the shaft body: online, the
    // state must go UNKNOWN and come back (not recorded: moves are not).
    stations.back().visibleWhileLeaving[int(OpticalBody::kShaftBody)] = false;
  }
  return std::make_unique<StationScenario>(std::move(stations), 0.5, false, duration_s);
}

}  // namespace emtrust::world
