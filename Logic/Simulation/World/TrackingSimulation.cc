#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

TrackedPose Tracked(const EmReading& reading) {
  return reading.valid ? TrackedPose{reading.pose, true} : TrackedPose{Rigid3::Identity(), false};
}

}  // namespace

OpticalSample MeasureOptical(const World& world, const SampleTime& time, Random& noise) {
  const SceneState scene = world.Scene(time.true_s);
  const WorldTruth truth = world.TruthOf(scene, time.true_s);
  const Rigid3* poses[kOpticalBodyCount] = {&truth.shaftBodyToTracker, &truth.emBodyToTracker,
                                            &truth.lapBodyToTracker, &truth.telescopeToTracker,
                                            &truth.tipBodyToTracker};
  OpticalSample sample;
  sample.trueTime_s = time.true_s;
  sample.time_s = time.recorded_s;
  for (int body = 0; body < kOpticalBodyCount; ++body) {
    // Noise is drawn for hidden bodies too, so that an occlusion does not shift later draws.
    const Rigid3 noisy = Noisy(noise, *poses[body], world.config().opticalNoise);
    sample.bodies[body] =
        scene.visible[body] ? TrackedPose{noisy, true} : TrackedPose{Rigid3::Identity(), false};
  }
  return sample;
}

EmSample MeasureEmSample(const World& world, const SampleTime& time, Random& noise) {
  const SceneState scene = world.Scene(time.true_s);
  const WorldTruth truth = world.TruthOf(scene, time.true_s);
  const EmFieldScene field = world.FieldOf(scene);
  EmSample sample;
  sample.trueTime_s = time.true_s;
  sample.time_s = time.recorded_s;
  sample.recording = scene.recording;
  const EmReading shaft = world.MeasureEm(noise, truth.shaftToEmTracker, field);
  const EmReading tip = world.MeasureEm(noise, truth.tipToEmTracker, field);
  sample.shaft = Tracked(shaft);
  sample.tip = Tracked(tip);
  if (truth.cylinderToEmTracker) {
    sample.cylinder = Tracked(world.MeasureEm(noise, *truth.cylinderToEmTracker, field));
  }
  sample.shaftTrueToTracker = truth.shaftToTracker;
  sample.tipTrueToTracker = truth.tipToTracker;
  sample.tipError_mm = (tip.pose.translation() - truth.tipToEmTracker.translation()).norm();
  sample.distortion = truth.distortion;
  return sample;
}

TrackingRecord SimulateTracking(const World& world, std::uint64_t seed) {
  Random opticalJitter = MakeRandom(seed, RandomStream::kOpticalJitter);
  Random opticalNoise = MakeRandom(seed, RandomStream::kOpticalNoise);
  Random emJitter = MakeRandom(seed, RandomStream::kEmJitter);
  Random emNoise = MakeRandom(seed, RandomStream::kEmNoise);
  TrackingRecord record;
  for (const SampleTime& time :
       SampleTimes(world.config().opticalClock, world.duration_s(), opticalJitter)) {
    record.optical.push_back(MeasureOptical(world, time, opticalNoise));
  }
  for (const SampleTime& time : SampleTimes(world.config().emClock, world.duration_s(), emJitter)) {
    record.em.push_back(MeasureEmSample(world, time, emNoise));
  }
  return record;
}

}  // namespace emtrust::world
