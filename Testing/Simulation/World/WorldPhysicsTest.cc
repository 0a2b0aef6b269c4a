// The simulated EM tracker against the physics it is built on.
#include <gtest/gtest.h>

#include <cmath>

#include "Simulation/World/ScenarioGeometry.h"
#include "Simulation/World/World.h"

namespace emtrust::world {
namespace {

WorldConfig NoiseFree() {
  WorldConfig config = DefaultWorldConfig();
  config.emNoise = PoseNoise{};
  config.opticalNoise = PoseNoise{};
  return config;
}

SceneState MidVolume() {
  SceneState scene;
  scene.shaftToEmTracker.linear() = ReferenceShaftRotation();
  scene.shaftToEmTracker.translation() = Eigen::Vector3d(300, 20, -10);
  return scene;
}

double ErrorWithRod(const World& world, const SceneState& base, double distance_mm) {
  SceneState scene = base;
  const Eigen::Vector3d axis = scene.shaftToEmTracker.linear().col(2);
  scene.rods = {RodNear(world.config(), SensorMidpoint(world.config(), scene), axis,
                        Eigen::Vector3d::UnitZ(), distance_mm, 0.8)};
  Random noise(1);
  const WorldTruth truth = world.TruthOf(scene, 0.0);
  const EmReading tip = world.MeasureEm(noise, truth.tipToEmTracker, world.FieldOf(scene));
  return (tip.pose.translation() - truth.tipToEmTracker.translation()).norm();
}

TEST(WorldPhysicsTest, NoMetalNoNoiseMeansNoError) {
  const World world(NoiseFree(), nullptr);
  Random random(3);
  for (int i = 0; i < 50; ++i) {
    const Rigid3 truth = RandomShaftPose(random, world.config(), 1.0);
    const EmReading reading = world.MeasureEm(random, truth, EmFieldScene{});
    EXPECT_TRUE(reading.valid);
    EXPECT_LT((reading.pose.matrix() - truth.matrix()).norm(), 1e-9);
  }
}

TEST(WorldPhysicsTest, NoMetalLeavesOnlyTheStatedNoise) {
  const World world(DefaultWorldConfig(), nullptr);
  Random random(4);
  const Rigid3 truth = MidVolume().shaftToEmTracker;
  double sum_mm2 = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const EmReading reading = world.MeasureEm(random, truth, EmFieldScene{});
    sum_mm2 += (reading.pose.translation() - truth.translation()).squaredNorm();
  }
  // RMS 1.4 mm; the sample RMS of 4000 draws is within ±3% (3 standard errors) of it.
  EXPECT_NEAR(std::sqrt(sum_mm2 / n), 1.4, 0.042);
}

TEST(WorldPhysicsTest, RodErrorGrowsAsItApproachesAndFallsOffFasterThanInverseDistance) {
  const World world(NoiseFree(), nullptr);
  const SceneState scene = MidVolume();
  double previous = std::numeric_limits<double>::infinity();
  for (double d : {25.0, 35.0, 50.0, 70.0, 100.0}) {
    const double error = ErrorWithRod(world, scene, d);
    EXPECT_LT(error, previous) << d;
    previous = error;
  }
  // README: pose errors fall between d⁻¹ and d⁻³ (slope about −2).
  const double slope =
      std::log(ErrorWithRod(world, scene, 100.0) / ErrorWithRod(world, scene, 30.0)) /
      std::log(100.0 / 30.0);
  EXPECT_LT(slope, -1.0);
  EXPECT_GT(slope, -3.5);
}

TEST(WorldPhysicsTest, SensorsCloseTogetherSeeSimilarDistortion) {
  const World world(NoiseFree(), nullptr);
  SceneState scene = MidVolume();
  scene.plate = true;
  const EmFieldScene field = world.FieldOf(scene);
  Random noise(1);
  auto errorAt = [&](double ahead_mm) {
    Rigid3 sensor = scene.shaftToEmTracker;
    sensor.translate(Eigen::Vector3d(0, 0, ahead_mm));
    return Eigen::Vector3d(world.MeasureEm(noise, sensor, field).pose.translation() -
                           sensor.translation());
  };
  const Eigen::Vector3d here = errorAt(0.0);
  EXPECT_GT(here.norm(), 1.0);  // the plate distorts
  // The error field is smooth: it changes about in proportion to the distance.
  const double near_mm = (errorAt(10.0) - here).norm();
  const double far_mm = (errorAt(100.0) - here).norm();
  EXPECT_LT(near_mm, 0.2 * here.norm());
  EXPECT_LT(near_mm, 0.3 * far_mm);
}

}  // namespace
}  // namespace emtrust::world
