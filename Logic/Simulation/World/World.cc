#include "Simulation/World/World.h"

#include "Simulation/EmField/MeasuredPose.h"
#include "Simulation/World/Laparoscope.h"

namespace emtrust::world {

World::World(WorldConfig config, std::unique_ptr<Scenario> scenario)
    : config_(std::move(config)), scenario_(std::move(scenario)) {}

WorldTruth World::Truth(double time_s) const { return TruthOf(Scene(time_s), time_s); }

WorldTruth World::TruthOf(const SceneState& scene, double time_s) const {
  const Rigid3 emTrackerToTracker = config_.EmTrackerToTracker();
  WorldTruth truth;
  truth.time_s = time_s;
  truth.steering = TipSteering(config_.transducer, scene.steering, scene.travel);
  truth.shaftToEmTracker = scene.shaftToEmTracker;
  truth.tipToEmTracker = scene.shaftToEmTracker * TipToShaft(config_.transducer, truth.steering);
  truth.shaftToTracker = emTrackerToTracker * truth.shaftToEmTracker;
  truth.tipToTracker = emTrackerToTracker * truth.tipToEmTracker;
  truth.shaftBodyToTracker = truth.shaftToTracker * config_.shaftToShaftBody.inverse();
  truth.emBodyToTracker = config_.emBodyToTracker;
  truth.tipBodyToTracker = truth.tipToTracker * config_.transducer.tipToTipBody.inverse();
  truth.lapBodyToTracker = scene.lapBodyToTracker;
  truth.telescope_rad = scene.telescope_rad;
  truth.telescopeToTracker =
      scene.lapBodyToTracker * TelescopeToLapBody(config_.laparoscope, scene.telescope_rad);
  truth.cameraToTracker =
      scene.lapBodyToTracker * CameraToLapBody(config_.laparoscope, scene.telescope_rad);
  truth.imageToTip = config_.ultrasound.ImageToTip();
  truth.pixelSpacing_mm = config_.ultrasound.pixelSpacing_mm;
  truth.imageToTracker = truth.tipToTracker.matrix() * truth.imageToTip;
  if (scene.cylinderToTip) truth.cylinderToEmTracker = truth.tipToEmTracker * *scene.cylinderToTip;
  truth.plate = scene.plate;
  for (Rod rod : scene.rods) {
    rod.start_mm = emTrackerToTracker * rod.start_mm;
    rod.end_mm = emTrackerToTracker * rod.end_mm;
    truth.rodsInTracker.push_back(rod);
  }
  truth.distortion = DistortionLabel(scene);
  return truth;
}

EmFieldScene World::FieldOf(const SceneState& scene) const {
  EmFieldScene field;
  if (scene.plate) {
    field.plate = config_.plate;
    field.plate->point_mm += scene.plateRaise_mm * config_.plate.normal;
  }
  field.rods = scene.rods;
  return field;
}

EmReading World::MeasureEm(Random& noise, const Rigid3& sensorToEmTracker,
                           const EmFieldScene& field) const {
  EmReading reading;
  const Rigid3 solved = MeasuredPose(sensorToEmTracker, field, &reading.fit);
  reading.valid = reading.fit.converged && reading.fit.relativeResidual <= config_.maxFitResidual;
  reading.pose = Noisy(noise, solved, config_.emNoise);
  return reading;
}

}  // namespace emtrust::world
