#include "Support/SyntheticSetup.h"

namespace emtrust::testing {
namespace {

Rigid3 PoseWithOffset(Random& random, const Eigen::Vector3d& offset_mm) {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = RandomRotation(random);
  pose.translation() = offset_mm;
  return pose;
}

}  // namespace

SyntheticSetup SyntheticSetup::Make(Random& random) {
  SyntheticSetup setup;
  setup.shaftToShaftBody = PoseWithOffset(random, Eigen::Vector3d(12.0, -35.0, 140.0));
  setup.emTrackerToEmBody = PoseWithOffset(random, Eigen::Vector3d(-40.0, 25.0, 60.0));
  setup.emBodyToTracker = PoseWithOffset(random, Eigen::Vector3d(150.0, -80.0, -1200.0));
  setup.tipToShaft = Rigid3::Identity();
  setup.tipToShaft.translation() = Eigen::Vector3d(0.0, 0.0, 25.0);
  return setup;
}

Rigid3 SyntheticSetup::RandomShaftToEmTracker(Random& random, double maxRotation_rad) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d position =
      volume.min_mm + (volume.max_mm - volume.min_mm)
                          .cwiseProduct(Eigen::Vector3d(unit(random), unit(random), unit(random)));
  // Reference orientation: the sensor's z axis along the transmitter's −x axis.
  const Eigen::Matrix3d reference =
      Eigen::AngleAxisd(-kPi / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = maxRotation_rad >= kPi
                      ? RandomRotation(random)
                      : Eigen::Matrix3d(RandomRotationUpTo(random, maxRotation_rad) * reference);
  pose.translation() = position;
  return pose;
}

HandEyeStation SyntheticSetup::TrueStation(const Rigid3& shaftToEmTracker) const {
  HandEyeStation station;
  station.shaftToEmTracker = shaftToEmTracker;
  station.emBodyToTracker = emBodyToTracker;
  const Rigid3 shaftToTracker = emBodyToTracker * emTrackerToEmBody * shaftToEmTracker;
  station.shaftBodyToTracker = shaftToTracker * shaftToShaftBody.inverse();
  return station;
}

HandEyeStation SyntheticSetup::NoisyStation(Random& random, const Rigid3& shaftToEmTracker) const {
  HandEyeStation station = TrueStation(shaftToEmTracker);
  station.shaftBodyToTracker = Perturb(random, station.shaftBodyToTracker, opticalNoise);
  station.emBodyToTracker = Perturb(random, station.emBodyToTracker, opticalNoise);
  station.shaftToEmTracker = Perturb(random, station.shaftToEmTracker, emNoise);
  return station;
}

std::vector<HandEyeStation> SyntheticSetup::Stations(Random& random, int count,
                                                     double maxRotation_rad, bool noiseFree) const {
  std::vector<HandEyeStation> stations;
  stations.reserve(count);
  for (int i = 0; i < count; ++i) {
    const Rigid3 truth = RandomShaftToEmTracker(random, maxRotation_rad);
    stations.push_back(noiseFree ? TrueStation(truth) : NoisyStation(random, truth));
  }
  return stations;
}

Rigid3 Perturb(Random& random, const Rigid3& pose, const TrackerNoise& noise) {
  const Rigid3 error = RandomNoise(random, noise.position_mm, RadFromDeg(noise.rotation_deg));
  Rigid3 measured = Rigid3::Identity();
  measured.linear() = pose.linear() * error.linear();
  measured.translation() = pose.translation() + error.translation();
  return measured;
}

}  // namespace emtrust::testing
