#include "Simulation/World/WorldRandom.h"

#include <cmath>

namespace emtrust::world {

Random MakeRandom(std::uint64_t seed, RandomStream stream) {
  std::seed_seq sequence{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(stream)};
  return Random(sequence);
}

double Uniform(Random& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

Eigen::Vector3d UniformIn(Random& random, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  const double x = Uniform(random, low.x(), high.x());
  const double y = Uniform(random, low.y(), high.y());
  const double z = Uniform(random, low.z(), high.z());
  return Eigen::Vector3d(x, y, z);
}

Eigen::Vector3d RandomDirection(Random& random) {
  Eigen::Vector3d v = GaussianVector(random, 1.0);
  while (v.norm() < 1e-6) v = GaussianVector(random, 1.0);
  return v.normalized();
}

Eigen::Vector3d GaussianVector(Random& random, double rms) {
  // Each component carries a third of the variance of the length.
  std::normal_distribution<double> normal(0.0, rms / std::sqrt(3.0));
  const double x = normal(random);
  const double y = normal(random);
  const double z = normal(random);
  return Eigen::Vector3d(x, y, z);
}

Rigid3 Noisy(Random& random, const Rigid3& pose, const PoseNoise& noise) {
  const Eigen::Vector3d rotation = GaussianVector(random, RadFromDeg(noise.rotation_deg));
  const Eigen::Vector3d translation = GaussianVector(random, noise.position_mm);
  Rigid3 noisy = Rigid3::Identity();
  const double angle = rotation.norm();
  const Eigen::Matrix3d turn = angle > 0.0
                                   ? Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix()
                                   : Eigen::Matrix3d::Identity();
  noisy.linear() = pose.linear() * turn;
  noisy.translation() = pose.translation() + translation;
  return noisy;
}

}  // namespace emtrust::world
