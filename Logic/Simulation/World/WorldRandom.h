#pragma once

#include <cstdint>
#include <random>

#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// The simulator's random numbers. std::mt19937_64 is specified bit for bit by the standard,
// and the draws below use only it and libstdc++'s normal and uniform distributions, so a seed
// gives the same world on every run of the same build.
using Random = std::mt19937_64;

// Independent generators for the parts of one run (motion, each device's noise and jitter):
// std::seed_seq mixes the seed with the stream number, so no two (seed, stream) pairs share a
// generator state.
enum class RandomStream : std::uint32_t {
  kMotion,
  kOpticalJitter,
  kOpticalNoise,
  kEmJitter,
  kEmNoise,
  kUltrasoundJitter,
  kLaparoscopeJitter
};
Random MakeRandom(std::uint64_t seed, RandomStream stream);

double Uniform(Random& random, double low, double high);
Eigen::Vector3d UniformIn(Random& random, const Eigen::Vector3d& low, const Eigen::Vector3d& high);
Eigen::Vector3d RandomDirection(Random& random);

// Isotropic Gaussian vector whose 3D length has RMS `rms`.
Eigen::Vector3d GaussianVector(Random& random, double rms);

// `pose` as a tracker with `noise` reports it: the orientation turned about the body's origin by
// a Gaussian rotation vector (RMS angle noise.rotation_deg), the position moved by a Gaussian
// vector (RMS length noise.position_mm).
Rigid3 Noisy(Random& random, const Rigid3& pose, const PoseNoise& noise);

}  // namespace emtrust::world
