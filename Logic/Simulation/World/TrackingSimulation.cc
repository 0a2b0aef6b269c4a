#include "Simulation/World/TrackingSimulation.h"

#include "Simulation/World/DeviceClock.h"

namespace emtrust::world {
namespace {

std::vector<OpticalSample> SimulateOptical(const World& world, Random& jitter, Random& noise) {
  const WorldConfig& config = world.config();
  std::vector<OpticalSample> samples;
  for (const SampleTime& time : SampleTimes(config.opticalClock, world.duration_s(), jitter)) {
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
      const Rigid3 noisy = Noisy(noise, *poses[body], config.opticalNoise);
      sample.bodies[body] =
          scene.visible[body] ? TrackedPose{noisy, true} : TrackedPose{Rigid3::Identity(), false};
    }
    samples.push_back(sample);
  }
  return samples;
}

TrackedPose Tracked(const EmReading& reading) {
  return reading.valid ? TrackedPose{reading.pose, true} : TrackedPose{Rigid3::Identity(), false};
}

std::vector<EmSample> SimulateEm(const World& world, Random& jitter, Random& noise) {
  std::vector<EmSample> samples;
  for (const SampleTime& time : SampleTimes(world.config().emClock, world.duration_s(), jitter)) {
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
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace

TrackingRecord SimulateTracking(const World& world, std::uint64_t seed) {
  Random opticalJitter = MakeRandom(seed, RandomStream::kOpticalJitter);
  Random opticalNoise = MakeRandom(seed, RandomStream::kOpticalNoise);
  Random emJitter = MakeRandom(seed, RandomStream::kEmJitter);
  Random emNoise = MakeRandom(seed, RandomStream::kEmNoise);
  TrackingRecord record;
  record.optical = SimulateOptical(world, opticalJitter, opticalNoise);
  record.em = SimulateEm(world, emJitter, emNoise);
  return record;
}

}  // namespace emtrust::world
