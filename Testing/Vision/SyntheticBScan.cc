#include "SyntheticBScan.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace emtrust::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A bright band starting at u = 0 with Gaussian-blurred edges: half height at u = 0.
double Band(double u, double thickness, double blur) {
  const double rise = 0.5 * std::erfc(-u / (std::sqrt(2.0) * blur));
  const double fall = 0.5 * std::erfc((u - thickness) / (std::sqrt(2.0) * blur));
  return rise * fall;
}

// Rayleigh sample of scale sigma, by inverting its distribution function.
double Rayleigh(std::mt19937& random, double sigma) {
  std::uniform_real_distribution<double> uniform(1e-12, 1.0);
  return sigma * std::sqrt(-2.0 * std::log(uniform(random)));
}

void AddBlobs(const BScanSpec& spec, std::mt19937& random, std::vector<double>& image) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double radius = 3.0;
  for (int b = 0; b < spec.blobs; ++b) {
    const double cx = uniform(random) * (spec.width - 1);
    const double top = 15.0;
    const double bottom = TrueDepth(spec, cx) - 20.0;
    if (bottom <= top) continue;
    const double cy = top + uniform(random) * (bottom - top);
    for (int y = std::max(0, int(cy - radius)); y <= std::min(spec.height - 1, int(cy + radius));
         ++y) {
      for (int x = std::max(0, int(cx - radius)); x <= std::min(spec.width - 1, int(cx + radius));
           ++x) {
        if (std::hypot(x - cx, y - cy) <= radius) image[y * spec.width + x] += spec.echoAmplitude;
      }
    }
  }
}

}  // namespace

double TrueDepth(const BScanSpec& spec, double x) {
  return spec.depthAtCentre_px +
         (x - 0.5 * (spec.width - 1)) * std::tan(spec.angle_deg * kPi / 180);
}

std::vector<std::uint8_t> MakeBScan(const BScanSpec& spec) {
  std::mt19937 random(spec.seed);
  std::vector<double> image(static_cast<std::size_t>(spec.width) * spec.height);
  // Rayleigh of unit mean: the echo's own speckle.
  const double unitMeanScale = 1.0 / std::sqrt(kPi / 2.0);
  for (int y = 0; y < spec.height; ++y) {
    for (int x = 0; x < spec.width; ++x) {
      const double edge = TrueDepth(spec, x);
      const double echo = Band(y - edge, spec.echoThickness_px, spec.edgeBlur_px);
      const double echo2 = Band(y - 2.0 * edge, spec.echoThickness_px, spec.edgeBlur_px);
      const double envelope = spec.echoAmplitude * (echo + spec.reverberationGain * echo2);
      image[y * spec.width + x] =
          Rayleigh(random, spec.speckleScale) + envelope * Rayleigh(random, unitMeanScale);
    }
  }
  AddBlobs(spec, random, image);
  std::vector<std::uint8_t> pixels(image.size());
  std::transform(image.begin(), image.end(), pixels.begin(),
                 [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); });
  return pixels;
}

}  // namespace emtrust::testing
