#include "HandEyeTestStations.h"

namespace emtrust::testing {

std::vector<HandEyeStation> StationsWithHalfTurns(Random& random, const SyntheticSetup& setup,
                                                  int count, int halfTurns, double halfTurn_deg) {
  const Rigid3 first = setup.RandomShaftToEmTracker(random, kPi);
  std::vector<HandEyeStation> stations{setup.TrueStation(first)};
  for (int k = 1; k < count; ++k) {
    Rigid3 pose = setup.RandomShaftToEmTracker(random, kPi);
    if (k <= halfTurns) {
      pose.linear() =
          first.linear() *
          Eigen::AngleAxisd(RadFromDeg(halfTurn_deg), RandomUnitVector(random)).toRotationMatrix();
    }
    stations.push_back(setup.TrueStation(pose));
  }
  return stations;
}

std::vector<HandEyeStation> StationsAboutOneAxis(Random& random, const SyntheticSetup& setup,
                                                 int count, bool noiseFree) {
  const Rigid3 reference = setup.RandomShaftToEmTracker(random, kPi);
  const Eigen::Vector3d axis = RandomUnitVector(random);
  std::uniform_real_distribution<double> angle_rad(-kPi, kPi);
  std::vector<HandEyeStation> stations;
  for (int k = 0; k < count; ++k) {
    Rigid3 pose = setup.RandomShaftToEmTracker(random, kPi);
    pose.linear() =
        reference.linear() * Eigen::AngleAxisd(angle_rad(random), axis).toRotationMatrix();
    stations.push_back(noiseFree ? setup.TrueStation(pose) : setup.NoisyStation(random, pose));
  }
  return stations;
}

std::vector<HandEyeStation> StationsWithMovingTransmitter(Random& random,
                                                          const SyntheticSetup& setup, int count,
                                                          double maxRotation_rad, double shift_mm,
                                                          double tilt_deg, bool noiseFree) {
  std::vector<HandEyeStation> stations;
  for (int k = 0; k < count; ++k) {
    SyntheticSetup moved = setup;
    moved.emBodyToTracker =
        setup.emBodyToTracker * RandomNoise(random, shift_mm, RadFromDeg(tilt_deg));
    const Rigid3 pose = setup.RandomShaftToEmTracker(random, maxRotation_rad);
    stations.push_back(noiseFree ? moved.TrueStation(pose) : moved.NoisyStation(random, pose));
  }
  return stations;
}

}  // namespace emtrust::testing
