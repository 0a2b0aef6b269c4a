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
}

}  // namespace emtrust
