#include "Simulation/Render/LaparoscopeRenderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include "Simulation/Render/CapsuleRay.h"
#include "Simulation/Render/TissueBackground.h"

namespace emtrust {
namespace {

constexpr double kAmbient = 0.12;  // light scattered back from the surrounding tissue
constexpr double kNearPlane_mm = 1.0;

struct PixelBox {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive; empty when u1 < u0
  bool empty() const { return u1 < u0 || v1 < v0; }
};

// A tool or the marker, ready for tracing: the marker is a capsule of length zero, a sphere.
struct PreparedObject {
  Capsule capsule;
  const ToolMaterial* material = nullptr;  // nullptr: the retro-reflective marker
  PixelBox box;
  bool cullTiles = true;     // false when the box reaches behind the near plane
  double farthest_mm = 0.0;  // from the camera centre to the capsule's farthest point
};

// The objects in LaparoscopeFrameInfo's order.
enum ObjectIndex { kTip, kDistractor, kMarker, kObjectCount };
using ObjectSet = std::array<const PreparedObject*, kObjectCount>;

PixelBox WholeImage(const RayTable& rays) {
  return PixelBox{0, 0, rays.width_px() - 1, rays.height_px() - 1};
}

// The pixels a capsule can cover. Its oriented bounding box projects (pinhole) into the convex
// hull of the corners' projections, whose bounding rectangle on the normalised plane is then
// distorted along its border: the distorted border encloses the distorted rectangle. A box
// reaching behind the near plane has no bounded projection: all pixels are tested.
PixelBox ScreenBounds(const Capsule& c, const RayTable& rays) {
  const Eigen::Vector3d e1 = c.axis.unitOrthogonal() * c.radius_mm;
  const Eigen::Vector3d e2 = c.axis.cross(e1);
  double x0 = rays.maximumX(), x1 = rays.minimumX(), y0 = rays.maximumY(), y1 = rays.minimumY();
  for (double s : {-c.radius_mm, c.length_mm + c.radius_mm}) {
    for (double i : {-1.0, 1.0}) {
      for (double j : {-1.0, 1.0}) {
        const Eigen::Vector3d p = c.start_mm + s * c.axis + i * e1 + j * e2;
        if (p.z() < kNearPlane_mm) return WholeImage(rays);
        x0 = std::min(x0, p.x() / p.z());
        x1 = std::max(x1, p.x() / p.z());
        y0 = std::min(y0, p.y() / p.z());
        y1 = std::max(y1, p.y() / p.z());
      }
    }
  }
  x0 = std::max(x0, rays.minimumX());
  x1 = std::min(x1, rays.maximumX());
  y0 = std::max(y0, rays.minimumY());
  y1 = std::min(y1, rays.maximumY());
  if (x0 > x1 || y0 > y1) return PixelBox{};
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  constexpr int kSamplesPerSide = 32;
  for (int k = 0; k <= kSamplesPerSide; ++k) {
    const double f = static_cast<double>(k) / kSamplesPerSide;
    const double x = x0 + f * (x1 - x0);
    const double y = y0 + f * (y1 - y0);
    for (const NormalisedPoint& q : {NormalisedPoint{x, y0}, NormalisedPoint{x, y1},
                                     NormalisedPoint{x0, y}, NormalisedPoint{x1, y}}) {
      const PixelPoint p = rays.camera().Distort(q);
      u0 = std::min(u0, p.x_px);
      u1 = std::max(u1, p.x_px);
      v0 = std::min(v0, p.y_px);
      v1 = std::max(v1, p.y_px);
    }
  }
  constexpr double kMargin_px = 3.0;  // the antialiased fringe and the border's sampling
  const PixelBox whole = WholeImage(rays);
  return PixelBox{std::max(whole.u0, static_cast<int>(std::floor(u0 - kMargin_px))),
                  std::max(whole.v0, static_cast<int>(std::floor(v0 - kMargin_px))),
                  std::min(whole.u1, static_cast<int>(std::ceil(u1 + kMargin_px))),
                  std::min(whole.v1, static_cast<int>(std::ceil(v1 + kMargin_px)))};
}

PreparedObject Prepare(const Capsule& capsule, const ToolMaterial* material, const RayTable& rays) {
  PreparedObject prepared;
  prepared.capsule = capsule;
  prepared.material = material;
  prepared.box = ScreenBounds(capsule, rays);
  const PixelBox whole = WholeImage(rays);
  prepared.cullTiles = !(prepared.box.u0 == whole.u0 && prepared.box.v0 == whole.v0 &&
                         prepared.box.u1 == whole.u1 && prepared.box.v1 == whole.v1);
  prepared.farthest_mm = std::max(capsule.start_mm.norm(),
                                  (capsule.start_mm + capsule.length_mm * capsule.axis).norm()) +
                         capsule.radius_mm;
  return prepared;
}

PreparedObject Prepare(const ToolCylinder& tool, const RayTable& rays) {
  return Prepare(
      Capsule{tool.base_mm, tool.direction.normalized(), tool.length_mm, 0.5 * tool.diameter_mm},
      &tool.material, rays);
}

PreparedObject Prepare(const MarkerSphere& marker, const RayTable& rays) {
  return Prepare(Capsule{marker.centre_mm, Eigen::Vector3d::UnitZ(), 0.0, 0.5 * marker.diameter_mm},
                 nullptr, rays);
}

// Whether any ray of a tile can come within the antialiasing fringe of the capsule. A ray at
// angle δ from the tile's centre ray passes a point at range ρ at most ρ·δ closer than the
// centre ray does, so the tile is skipped when the centre ray's line stays farther than the
// radius plus ρ_max·δ plus two pixels' worth at ρ_max.
bool TileMayHit(const PreparedObject& tool, const RayTable::Tile& tile, double focal_px) {
  if (!tool.cullTiles) return true;
  const Capsule& c = tool.capsule;
  const Eigen::Vector3d d(tile.centre[0], tile.centre[1], tile.centre[2]);
  const Eigen::Vector3d w = -c.start_mm;
  const double da = d.dot(c.axis);
  const double dw = d.dot(w);
  const double aw = c.axis.dot(w);
  const double denominator = 1.0 - da * da;
  const double t = denominator > 1e-12 ? (aw * da - dw) / denominator : -dw;
  const double s = std::clamp(aw + t * da, 0.0, c.length_mm);
  const double distance_mm = (w + (s * da - dw) * d - s * c.axis).norm();
  const double reach_mm =
      c.radius_mm + tool.farthest_mm * (tile.angularRadius_rad + 2.0 / focal_px);
  return distance_mm <= reach_mm;
}

bool Inside(const PixelBox& box, int u, int v) {
  return u >= box.u0 && u <= box.u1 && v >= box.v0 && v <= box.v1;
}

// Light and eye both at the lens: the light direction is the view direction, and the
// Blinn–Phong half vector equals it, so the highlight sits where the normal faces the lens.
Eigen::Vector3d Shade(const ToolMaterial& m, const CapsuleSample& s, double x, double y) {
  const Eigen::Vector3d toLens = -Eigen::Vector3d(x, y, 1.0).normalized();
  const double facing = std::max(0.0, s.normal.dot(toLens));
  return m.albedo * (kAmbient + (1.0 - kAmbient) * facing) +
         Eigen::Vector3d::Constant(m.specular * std::pow(facing, m.shininess));
}

// The glass beads of a passive marker return the light to the lens at any incidence, so the
// disc is nearly uniform; it dims a little towards the rim, where the beads are seen obliquely
// and fewer of them face the lens, which also softens its edge.
Eigen::Vector3d ShadeRetroReflector(const CapsuleSample& s, double x, double y) {
  const Eigen::Vector3d kPeak(0.97, 0.97, 0.95);  // near white, saturating the bright centre
  constexpr double kRimDimming = 0.3;
  const Eigen::Vector3d toLens = -Eigen::Vector3d(x, y, 1.0).normalized();
  const double facing = std::max(0.0, s.normal.dot(toLens));
  return kPeak * (1.0 - kRimDimming * (1.0 - facing) * (1.0 - facing));
}

struct Layer {
  double coverage = 0.0;
  double depth_mm = 0.0;
  Eigen::Vector3d colour;
  int object = 0;
};

bool TraceObject(const PreparedObject* object, int u, int v, const float* ray, double focal_px,
                 Layer* layer) {
  if (object == nullptr || !Inside(object->box, u, v)) return false;
  CapsuleSample sample;
  if (!TraceCapsule(object->capsule, ray[0], ray[1], focal_px, &sample)) return false;
  layer->coverage = sample.coverage;
  layer->depth_mm = sample.depth_mm;
  layer->colour = object->material != nullptr ? Shade(*object->material, sample, ray[0], ray[1])
                                              : ShadeRetroReflector(sample, ray[0], ray[1]);
  return true;
}

std::uint8_t Blend(std::uint8_t under, double over, double coverage) {
  const double value = (1.0 - coverage) * under + coverage * std::min(1.0, over) * 255.0;
  return static_cast<std::uint8_t>(std::clamp(value + 0.5, 0.0, 255.0));
}

void Composite(const Layer& layer, std::uint8_t* pixel) {
  for (int c = 0; c < 3; ++c) pixel[c] = Blend(pixel[c], layer.colour[c], layer.coverage);
}

PixelBox Union(const PixelBox& a, const PixelBox& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return PixelBox{std::min(a.u0, b.u0), std::min(a.v0, b.v0), std::max(a.u1, b.u1),
                  std::max(a.v1, b.v1)};
}

// Traces the pixels of `part` against the objects that may cover them and composites them
// farthest first over the tissue already in `out`; an object's pixel counts when its visible
// share (its coverage less what nearer objects cover) is at least half.
void RenderPixels(const PixelBox& part, const ObjectSet& objects, double focal_px,
                  const RayTable& rays, Rgb8Image& out, std::array<int, kObjectCount>& pixels) {
  for (int v = part.v0; v <= part.v1; ++v) {
    for (int u = part.u0; u <= part.u1; ++u) {
      const float* ray = rays.Ray(u, v);
      std::array<Layer, kObjectCount> layers;
      int count = 0;
      for (int k = 0; k < kObjectCount; ++k) {
        if (TraceObject(objects[k], u, v, ray, focal_px, &layers[count])) {
          layers[count++].object = k;
        }
      }
      if (count == 0) continue;
      // At most three layers: an insertion sort, farthest first.
      for (int i = 1; i < count; ++i) {
        for (int j = i; j > 0 && layers[j - 1].depth_mm < layers[j].depth_mm; --j) {
          std::swap(layers[j - 1], layers[j]);
        }
      }
      std::uint8_t* pixel = out.Row(v) + 3 * u;
      for (int i = 0; i < count; ++i) Composite(layers[i], pixel);
      double uncovered = 1.0;
      for (int i = count - 1; i >= 0; --i) {
        pixels[layers[i].object] += uncovered * layers[i].coverage >= 0.5;
        uncovered *= 1.0 - layers[i].coverage;
      }
    }
  }
}

}  // namespace

LaparoscopeRenderer::LaparoscopeRenderer(const CameraModel& camera, std::uint32_t seed)
    : rays_(camera) {
  PaintTissue(rays_, seed, background_);
}

LaparoscopeFrameInfo LaparoscopeRenderer::Render(const LaparoscopeScene& scene,
                                                 Rgb8Image& out) const {
  out.Resize(background_.width, background_.height);
  for (int v = 0; v < out.height; ++v) {
    std::memcpy(out.Row(v), background_.Row(v), static_cast<std::size_t>(out.width) * 3);
  }
  std::array<PreparedObject, kObjectCount> prepared;
  ObjectSet objects{};
  if (scene.tip) objects[kTip] = &(prepared[kTip] = Prepare(*scene.tip, rays_));
  if (scene.distractor) {
    objects[kDistractor] = &(prepared[kDistractor] = Prepare(*scene.distractor, rays_));
  }
  if (scene.marker) objects[kMarker] = &(prepared[kMarker] = Prepare(*scene.marker, rays_));
  PixelBox box;
  for (const PreparedObject* object : objects) {
    if (object != nullptr) box = Union(box, object->box);
  }
  // The mean focal length sets the antialiasing width only: the 50 % point does not use it.
  const double focal_px = 0.5 * (camera().fx_px() + camera().fy_px());
  std::array<int, kObjectCount> pixels{};
  if (box.empty()) return LaparoscopeFrameInfo{};
  constexpr int kTile = RayTable::kTile;
  for (int ty = box.v0 / kTile; ty <= box.v1 / kTile; ++ty) {
    for (int tx = box.u0 / kTile; tx <= box.u1 / kTile; ++tx) {
      const RayTable::Tile& tile = rays_.TileAt(tx, ty);
      ObjectSet here{};
      bool any = false;
      for (int k = 0; k < kObjectCount; ++k) {
        if (objects[k] != nullptr && TileMayHit(*objects[k], tile, focal_px)) {
          here[k] = objects[k];
          any = true;
        }
      }
      if (!any) continue;
      const PixelBox part{std::max(box.u0, tx * kTile), std::max(box.v0, ty * kTile),
                          std::min(box.u1, tx * kTile + kTile - 1),
                          std::min(box.v1, ty * kTile + kTile - 1)};
      RenderPixels(part, here, focal_px, rays_, out, pixels);
    }
  }
  return LaparoscopeFrameInfo{pixels[kTip], pixels[kDistractor], pixels[kMarker]};
}

}  // namespace emtrust
