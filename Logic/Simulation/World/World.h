#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "Simulation/EmField/PoseSolver.h"
#include "Simulation/World/Scenario.h"
#include "Simulation/World/WorldRandom.h"

namespace emtrust::world {

// The true state of the setup at one instant, in the frames of ARCHITECTURE §1: what a
// renderer draws and what the recorder writes as ground truth.
struct WorldTruth {
  double time_s = 0.0;  // true time
  Rigid3 shaftToEmTracker = Rigid3::Identity();
  Rigid3 tipToEmTracker = Rigid3::Identity();
  Rigid3 shaftToTracker = Rigid3::Identity();
  Rigid3 tipToTracker = Rigid3::Identity();
  Rigid3 shaftBodyToTracker = Rigid3::Identity();
  Rigid3 emBodyToTracker = Rigid3::Identity();
  Rigid3 tipBodyToTracker = Rigid3::Identity();
  Rigid3 lapBodyToTracker = Rigid3::Identity();
  Rigid3 telescopeToTracker = Rigid3::Identity();
  // LapBodyToTracker · CameraToLapBody(telescope angle): the laparoscope camera, OpenCV axes.
  Rigid3 cameraToTracker = Rigid3::Identity();
  double telescope_rad = 0.0;
  Steering steering;  // the tip's own (the wheels' less the cable slack)
  Eigen::Matrix4d imageToTip = Eigen::Matrix4d::Identity();  // pixel spacing included
  Eigen::Vector2d pixelSpacing_mm = Eigen::Vector2d::Ones();
  Eigen::Matrix4d imageToTracker = Eigen::Matrix4d::Identity();
  std::optional<Rigid3> cylinderToEmTracker;
  bool plate = false;
  std::vector<Rod> rodsInTracker;  // the rods, Tracker coordinates
  const char* distortion = "none";
};

// An EM tracker's answer for one sensor: the pose re-solved from the distorted field, with the
// static noise on top, and whether the tracker would call it valid.
struct EmReading {
  Rigid3 pose = Rigid3::Identity();
  bool valid = true;
  PoseFit fit;
};

// The simulated setup: the configuration's geometry and true calibrations, moved by a scenario.
class World {
 public:
  World(WorldConfig config, std::unique_ptr<Scenario> scenario);

  const WorldConfig& config() const { return config_; }
  double duration_s() const { return scenario_->duration_s(); }
  SceneState Scene(double time_s) const { return scenario_->At(time_s); }
  UltrasoundPhantom PhantomInEmTracker() const { return scenario_->PhantomInEmTracker(); }

  // The truth query for renderers and the recorder.
  WorldTruth Truth(double time_s) const;
  WorldTruth TruthOf(const SceneState& scene, double time_s) const;

  // The metal of `scene` as the EM field model takes it.
  EmFieldScene FieldOf(const SceneState& scene) const;

  // What the EM tracker reports for a sensor truly at `sensorToEmTracker` amid `field`.
  EmReading MeasureEm(Random& noise, const Rigid3& sensorToEmTracker,
                      const EmFieldScene& field) const;

 private:
  WorldConfig config_;
  std::unique_ptr<Scenario> scenario_;
};

}  // namespace emtrust::world
