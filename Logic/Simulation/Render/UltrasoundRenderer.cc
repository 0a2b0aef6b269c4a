#include "Simulation/Render/UltrasoundRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace emtrust {
namespace {

// The image model's numbers (README.md): a 5 MHz linear array after time-gain compensation.
constexpr double kSpeckleSigma = 26.0;          // grey levels, at the top of the image
constexpr double kAttenuation_per_mm = 0.012;   // amplitude, ~1 dB/cm left after TGC
constexpr double kLateralGrain_mm = 0.15;       // speckle's Gaussian σ across the beam
constexpr double kAxialGrain_mm = 0.07;         // and along it
constexpr double kPlaneEcho = 190.0;            // grey levels of a plane hit head-on
constexpr double kPlaneEchoThickness_mm = 1.0;  // the pulse's length in the image
constexpr double kPlaneEdge_mm = 0.12;          // σ of its leading and trailing edges
constexpr double kShadow = 0.55;                // speckle left below a plane
constexpr std::array<double, 2> kReverberations = {0.35, 0.12};  // at 2× and 3× the depth
constexpr double kWireEcho = 210.0;
constexpr double kSpotLateral_mm = 0.35;  // the point spread function's σ
constexpr double kSpotAxial_mm = 0.15;
constexpr double kCometSpacing_mm = 0.8;  // reverberation inside the wire
constexpr double kCometDecay = 0.45;
constexpr int kCometEchoes = 5;
constexpr double kTargetEcho = 230.0;
constexpr int kProfileSteps = 16;  // profile samples per pixel

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::uint64_t Mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

// A hash of the pose's bits and the seed: where in the speckle tile this frame's window lies.
std::uint64_t PoseHash(const Rigid3& pose, std::uint32_t seed) {
  std::uint64_t h = Mix(seed + 0x9E3779B97F4A7C15ull);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::uint64_t bits = 0;
      const double value = pose.matrix()(r, c);
      std::memcpy(&bits, &value, sizeof bits);
      h = Mix(h ^ bits);
    }
  }
  return h;
}

std::uint8_t AddSaturated(std::uint8_t pixel, double amount) {
  return static_cast<std::uint8_t>(std::min(255.0, pixel + amount + 0.5));
}

}  // namespace

UltrasoundRenderer::UltrasoundRenderer(const BScanGeometry& geometry, UltrasoundPhantom phantom,
                                       std::uint32_t seed)
    : geometry_(geometry),
      phantom_(std::move(phantom)),
      seed_(seed),
      speckle_(seed, kLateralGrain_mm / geometry.spacingX_mm,
               kAxialGrain_mm / geometry.spacingY_mm),
      rowGain_(static_cast<std::size_t>(std::max(0, geometry.height_px))) {
  for (int v = 0; v < geometry.height_px; ++v) {
    rowGain_[v] = static_cast<float>(kSpeckleSigma / SpeckleTile::kSigma *
                                     std::exp(-kAttenuation_per_mm * v * geometry.spacingY_mm));
  }
  // Rise and fall as Gaussian-blurred steps: the rise's half height is at the leading edge.
  const double edge_px = kPlaneEdge_mm / geometry.spacingY_mm;
  const double thickness_px = kPlaneEchoThickness_mm / geometry.spacingY_mm;
  echoProfileStart_px_ = -4.0 * edge_px;
  const int samples = static_cast<int>(std::ceil((thickness_px + 8.0 * edge_px) * kProfileSteps));
  echoProfile_.resize(static_cast<std::size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) {
    const double t = echoProfileStart_px_ + static_cast<double>(i) / kProfileSteps;
    echoProfile_[i] =
        static_cast<float>(NormalCdf(t / edge_px) * NormalCdf((thickness_px - t) / edge_px));
  }
}

void UltrasoundRenderer::Render(const Rigid3& imageToPhantom, Gray8Image& out) const {
  out.Resize(geometry_.width_px, geometry_.height_px);
  const std::uint64_t hash = PoseHash(imageToPhantom, seed_);
  const int mask = SpeckleTile::kSize - 1;
  const int offsetX = static_cast<int>(hash & mask);
  const int offsetY = static_cast<int>((hash >> 20) & mask);
  // At most a few planes: their lines are recomputed per row rather than stored.
  for (int v = 0; v < out.height; ++v) {
    const std::uint8_t* tile = speckle_.Row((v + offsetY) & mask);
    std::uint8_t* row = out.Row(v);
    const float gain = rowGain_[v];
    for (int u = 0; u < out.width; ++u) {
      row[u] = static_cast<std::uint8_t>(std::min(255.0f, tile[(u + offsetX) & mask] * gain));
    }
  }
  for (const PhantomPlane& plane : phantom_.planes) {
    const PlaneInImage line = PlaneCrossing(geometry_, plane, imageToPhantom);
    if (line.visible) AddPlaneEchoes(line, out);
  }
  const double sigmaX_px = kSpotLateral_mm / geometry_.spacingX_mm;
  const double sigmaY_px = kSpotAxial_mm / geometry_.spacingY_mm;
  for (const PhantomWire& wire : phantom_.wires) {
    const PointInImage spot = WireCrossing(geometry_, wire, imageToPhantom);
    if (!spot.visible) continue;
    double amplitude = kWireEcho;
    for (int k = 0; k <= kCometEchoes; ++k, amplitude *= kCometDecay) {
      const double y_px = spot.y_px + k * kCometSpacing_mm / geometry_.spacingY_mm;
      AddSpot(spot.x_px, y_px, sigmaX_px, sigmaY_px, amplitude, out);
    }
  }
  for (const PhantomSphere& target : phantom_.targets) {
    const PointInImage spot = TargetCrossing(geometry_, target, imageToPhantom);
    if (!spot.visible) continue;
    const double radius_mm = 0.5 * target.diameter_mm;
    AddSpot(spot.x_px, spot.y_px, std::max(sigmaX_px, 0.5 * radius_mm / geometry_.spacingX_mm),
            std::max(sigmaY_px, 0.5 * radius_mm / geometry_.spacingY_mm), kTargetEcho * spot.echo,
            out);
  }
}

// Along each column: the speckle below the plane dimmed (less energy passes the reflector),
// then the echo at the plane and its reverberations, the pulse bouncing between the
// transducer face and the plane, at integer multiples of its depth.
void UltrasoundRenderer::AddPlaneEchoes(const PlaneInImage& plane, Gray8Image& out) const {
  const int last = static_cast<int>(echoProfile_.size()) - 1;
  for (int u = 0; u < out.width; ++u) {
    const double depth_px = plane.DepthAt_px(u);
    for (int v = std::max(0, static_cast<int>(std::ceil(depth_px))); v < out.height; ++v) {
      std::uint8_t& pixel = out.Row(v)[u];
      pixel = static_cast<std::uint8_t>(pixel * kShadow);
    }
    for (int k = 0; k <= static_cast<int>(kReverberations.size()); ++k) {
      const double edge_px = (k + 1) * depth_px;
      const double amplitude = kPlaneEcho * plane.echo * (k == 0 ? 1.0 : kReverberations[k - 1]);
      const double start_px = edge_px + echoProfileStart_px_;
      const int v0 = std::max(0, static_cast<int>(std::ceil(start_px)));
      const int v1 = std::min(
          out.height - 1, static_cast<int>(std::floor(start_px + last / double(kProfileSteps))));
      for (int v = v0; v <= v1; ++v) {
        const int i = static_cast<int>(std::lround((v - start_px) * kProfileSteps));
        std::uint8_t& pixel = out.Row(v)[u];
        pixel = AddSaturated(pixel, amplitude * echoProfile_[std::clamp(i, 0, last)]);
      }
    }
  }
}

// A separable Gaussian, its weights on the stack, cut at 3.5 σ (and at 31 px each side).
void UltrasoundRenderer::AddSpot(double x_px, double y_px, double sigmaX_px, double sigmaY_px,
                                 double amplitude, Gray8Image& out) const {
  constexpr int kMaximumHalfWidth = 31;
  const int halfX = std::min(kMaximumHalfWidth, static_cast<int>(std::ceil(3.5 * sigmaX_px)));
  const int halfY = std::min(kMaximumHalfWidth, static_cast<int>(std::ceil(3.5 * sigmaY_px)));
  const int u0 = static_cast<int>(std::lround(x_px)) - halfX;
  const int v0 = static_cast<int>(std::lround(y_px)) - halfY;
  std::array<double, 2 * kMaximumHalfWidth + 1> wx{}, wy{};
  for (int i = 0; i <= 2 * halfX; ++i) {
    wx[i] = std::exp(-0.5 * std::pow((u0 + i - x_px) / sigmaX_px, 2));
  }
  for (int j = 0; j <= 2 * halfY; ++j) {
    wy[j] = amplitude * std::exp(-0.5 * std::pow((v0 + j - y_px) / sigmaY_px, 2));
  }
  for (int j = 0; j <= 2 * halfY; ++j) {
    const int v = v0 + j;
    if (v < 0 || v >= out.height) continue;
    std::uint8_t* row = out.Row(v);
    for (int i = 0; i <= 2 * halfX; ++i) {
      const int u = u0 + i;
      if (u >= 0 && u < out.width) row[u] = AddSaturated(row[u], wx[i] * wy[j]);
    }
  }
}

}  // namespace emtrust
