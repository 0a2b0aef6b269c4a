#include "Simulation/Render/RayTable.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace emtrust {

RayTable::RayTable(const CameraModel& camera)
    : camera_(camera),
      rays_(2 * static_cast<std::size_t>(camera.width_px()) * camera.height_px()),
      minimumX_(std::numeric_limits<double>::infinity()),
      maximumX_(-std::numeric_limits<double>::infinity()),
      minimumY_(std::numeric_limits<double>::infinity()),
      maximumY_(-std::numeric_limits<double>::infinity()) {
  constexpr float kNoRay = std::numeric_limits<float>::quiet_NaN();
  std::size_t i = 0;
  for (int v = 0; v < camera.height_px(); ++v) {
    for (int u = 0; u < camera.width_px(); ++u, i += 2) {
      const std::optional<NormalisedPoint> ray = camera.Undistort(PixelPoint{double(u), double(v)});
      rays_[i] = ray ? static_cast<float>(ray->x) : kNoRay;
      rays_[i + 1] = ray ? static_cast<float>(ray->y) : kNoRay;
      if (!ray) continue;
      minimumX_ = std::min(minimumX_, ray->x);
      maximumX_ = std::max(maximumX_, ray->x);
      minimumY_ = std::min(minimumY_, ray->y);
      maximumY_ = std::max(maximumY_, ray->y);
    }
  }
  MakeTiles();
}

void RayTable::MakeTiles() {
  tiles_.resize(static_cast<std::size_t>(tilesX()) * tilesY());
  for (int ty = 0; ty < tilesY(); ++ty) {
    for (int tx = 0; tx < tilesX(); ++tx) {
      const int u0 = tx * kTile, v0 = ty * kTile;
      const int u1 = std::min(width_px(), u0 + kTile) - 1;
      const int v1 = std::min(height_px(), v0 + kTile) - 1;
      const std::optional<NormalisedPoint> c =
          camera_.Undistort(PixelPoint{0.5 * (u0 + u1), 0.5 * (v0 + v1)});
      Tile& tile = tiles_[static_cast<std::size_t>(ty) * tilesX() + tx];
      const double cx = c ? c->x : 0.0, cy = c ? c->y : 0.0;
      const double norm = std::sqrt(cx * cx + cy * cy + 1.0);
      tile.centre[0] = cx / norm;
      tile.centre[1] = cy / norm;
      tile.centre[2] = 1.0 / norm;
      // No usable centre: a radius that no test can beat, so the tile is never skipped.
      tile.angularRadius_rad = c ? 0.0 : 4.0;
      for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
          const float* ray = Ray(u, v);
          if (std::isnan(ray[0])) continue;
          const double cosine =
              (ray[0] * tile.centre[0] + ray[1] * tile.centre[1] + tile.centre[2]) /
              std::sqrt(double(ray[0]) * ray[0] + double(ray[1]) * ray[1] + 1.0);
          tile.angularRadius_rad =
              std::max(tile.angularRadius_rad, std::acos(std::min(1.0, cosine)));
        }
      }
    }
  }
}

}  // namespace emtrust
