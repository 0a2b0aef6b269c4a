#include "Simulation/Render/SpeckleTile.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace emtrust {

SpeckleTile::SpeckleTile(std::uint32_t seed, double lateralGrain_px, double axialGrain_px)
    : values_(static_cast<std::size_t>(kSize) * kSize) {
  cv::RNG random(0x5eed0000ull + seed);
  cv::Mat in(kSize, kSize, CV_64F), quadrature(kSize, kSize, CV_64F);
  random.fill(in, cv::RNG::NORMAL, 0.0, 1.0);
  random.fill(quadrature, cv::RNG::NORMAL, 0.0, 1.0);
  // Blurring the field wrapped around (padded with its own opposite edges) keeps the tile
  // seamless where a frame wraps across it.
  const int pad = static_cast<int>(std::ceil(4.0 * std::max(lateralGrain_px, axialGrain_px)));
  for (cv::Mat* part : {&in, &quadrature}) {
    cv::Mat padded;
    cv::copyMakeBorder(*part, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
    cv::GaussianBlur(padded, padded, cv::Size(), lateralGrain_px, axialGrain_px);
    *part = padded(cv::Rect(pad, pad, kSize, kSize)).clone();
  }
  cv::Mat magnitude;
  cv::magnitude(in, quadrature, magnitude);
  // A Rayleigh variable of scale σ has E[A²] = 2σ².
  const double sigma = std::sqrt(0.5 * cv::mean(magnitude.mul(magnitude))[0]);
  for (int y = 0; y < kSize; ++y) {
    const double* row = magnitude.ptr<double>(y);
    for (int x = 0; x < kSize; ++x) {
      values_[static_cast<std::size_t>(y) * kSize + x] =
          static_cast<std::uint8_t>(std::min(255.0, row[x] / sigma * kSigma + 0.5));
    }
  }
}

}  // namespace emtrust
