#include "Simulation/Render/TissueBackground.h"

#include <algorithm>
#include <cmath>

namespace emtrust {
namespace {

// A well-mixed 32-bit hash of a lattice point (after the splitmix64 finaliser).
double LatticeValue(std::int64_t i, std::int64_t j, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
                    (static_cast<std::uint64_t>(seed) << 32);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
}

// Value noise in [0, 1): lattice values blended with a C¹ smoothstep, so that the tissue has
// no creases that an edge detector would take for lines.
double ValueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx);
  const auto j = static_cast<std::int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  const double top = LatticeValue(i, j, seed) * (1 - sx) + LatticeValue(i + 1, j, seed) * sx;
  const double bottom =
      LatticeValue(i, j + 1, seed) * (1 - sx) + LatticeValue(i + 1, j + 1, seed) * sx;
  return top * (1 - sy) + bottom * sy;
}

// Three octaves, features of about 0.25, 0.12 and 0.06 in normalised units (15°, 7°, 3.5°).
double Fractal(double x, double y, std::uint32_t seed) {
  return 0.55 * ValueNoise(4.0 * x, 4.0 * y, seed) +
         0.30 * ValueNoise(8.0 * x + 17.3, 8.0 * y, seed + 1) +
         0.15 * ValueNoise(16.0 * x, 16.0 * y + 5.1, seed + 2);
}

std::uint8_t ToByte(double value) {
  return static_cast<std::uint8_t>(std::clamp(value * 255.0 + 0.5, 0.0, 255.0));
}

}  // namespace

void PaintTissue(const RayTable& rays, std::uint32_t seed, Rgb8Image& out) {
  out.Resize(rays.width_px(), rays.height_px());
  const double cornerRadius2 =
      std::max({rays.minimumX() * rays.minimumX(), rays.maximumX() * rays.maximumX()}) +
      std::max({rays.minimumY() * rays.minimumY(), rays.maximumY() * rays.maximumY()});
  for (int v = 0; v < out.height; ++v) {
    std::uint8_t* row = out.Row(v);
    for (int u = 0; u < out.width; ++u, row += 3) {
      const float* ray = rays.Ray(u, v);
      if (std::isnan(ray[0])) {
        row[0] = row[1] = row[2] = 0;
        continue;
      }
      const double x = ray[0];
      const double y = ray[1];
      const double shade = 0.70 + 0.45 * Fractal(x, y, seed);
      const double fat = std::clamp(3.0 * (Fractal(x + 3.1, y - 1.7, seed + 7) - 0.58), 0.0, 1.0);
      // Vessels: the soft valleys where a rotated, warped noise field crosses one half; the
      // rotation and warp hide the lattice, whose axes would otherwise show.
      const double rx = 0.8 * x - 0.6 * y + 0.15 * ValueNoise(9 * x, 9 * y, seed + 13);
      const double ry = 0.6 * x + 0.8 * y;
      const double vessel = std::exp(-std::pow((Fractal(rx, ry, seed + 11) - 0.5) / 0.02, 2));
      const double light = 1.0 - 0.45 * (x * x + y * y) / cornerRadius2;
      const double r = (0.66 * (1 - fat) + 0.80 * fat) * (1.0 - 0.22 * vessel);
      const double g = (0.20 * (1 - fat) + 0.58 * fat) * (1.0 - 0.35 * vessel);
      const double b = (0.17 * (1 - fat) + 0.30 * fat) * (1.0 - 0.30 * vessel);
      const double k = shade * light;
      row[0] = ToByte(k * r);
      row[1] = ToByte(k * g);
      row[2] = ToByte(k * b);
    }
  }
}

}  // namespace emtrust
