#pragma once

#include <vector>

#include "Vision/CameraModel.h"

namespace emtrust {

// The undistorted normalised ray (x, y, 1) of every pixel of a camera, computed once: rendering
// by inverse mapping then costs no distortion model per frame. Pixels whose ray the lens model
// cannot invert hold NaN, which every test against a ray rejects.
class RayTable {
 public:
  explicit RayTable(const CameraModel& camera);

  const CameraModel& camera() const { return camera_; }
  int width_px() const { return camera_.width_px(); }
  int height_px() const { return camera_.height_px(); }

  // The ray of pixel (u, v): x at [0], y at [1].
  const float* Ray(int u, int v) const {
    return &rays_[2 * (static_cast<std::size_t>(v) * camera_.width_px() + u)];
  }

  // The pixels in square tiles of kTile × kTile (cut at the image's right and bottom edges),
  // each with the unit ray of its centre and the largest angle from it to any of its pixels'
  // rays: a renderer can skip a tile whose rays cannot come near an object.
  static constexpr int kTile = 16;
  struct Tile {
    double centre[3];
    double angularRadius_rad;
  };
  int tilesX() const { return (width_px() + kTile - 1) / kTile; }
  int tilesY() const { return (height_px() + kTile - 1) / kTile; }
  const Tile& TileAt(int tx, int ty) const {
    return tiles_[static_cast<std::size_t>(ty) * tilesX() + tx];
  }

  // Bounds of all rays' x and y: what lies outside cannot be seen.
  double minimumX() const { return minimumX_; }
  double maximumX() const { return maximumX_; }
  double minimumY() const { return minimumY_; }
  double maximumY() const { return maximumY_; }

 private:
  void MakeTiles();

  CameraModel camera_;
  std::vector<float> rays_;
  std::vector<Tile> tiles_;
  double minimumX_ = 0.0;
  double maximumX_ = 0.0;
  double minimumY_ = 0.0;
  double maximumY_ = 0.0;
};

}  // namespace emtrust
