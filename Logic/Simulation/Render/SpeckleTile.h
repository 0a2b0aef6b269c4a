#pragma once

#include <cstdint>
#include <vector>

namespace emtrust {

// A square, seeded tile of fully developed speckle: the magnitude of a complex Gaussian field
// blurred by an anisotropic point spread function (grains longer laterally than axially, as a
// linear array's are), so that its values are Rayleigh distributed. Stored as bytes with the
// Rayleigh σ at kSigma, so a frame reads 1 byte per pixel.
class SpeckleTile {
 public:
  static constexpr int kSize = 1024;  // a power of two: wrapping is a mask
  static constexpr double kSigma = 32.0;

  SpeckleTile(std::uint32_t seed, double lateralGrain_px, double axialGrain_px);

  const std::uint8_t* Row(int y) const { return &values_[static_cast<std::size_t>(y) * kSize]; }

 private:
  std::vector<std::uint8_t> values_;
};

}  // namespace emtrust
