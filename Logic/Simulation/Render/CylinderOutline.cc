#include "Simulation/Render/CylinderOutline.h"

#include <Eigen/Geometry>
#include <cmath>

namespace emtrust {

// With p the point of the axis nearest the camera centre (D = |p|), u = p / D and
// v = d × u, a plane through the centre containing the axis direction has a normal
// n = cos θ u + sin θ v (n ⊥ d) and lies n · p = D cos θ from the axis: tangency is
// cos θ = r / D, and the two signs of sin θ are the two edges.
std::optional<CylinderOutline> OutlineOf(const ToolCylinder& tool, const CameraModel& camera) {
  const Eigen::Vector3d d = tool.direction.normalized();
  const Eigen::Vector3d p = tool.base_mm - tool.base_mm.dot(d) * d;
  const double distance_mm = p.norm();
  const double radius_mm = 0.5 * tool.diameter_mm;
  if (!(distance_mm > radius_mm)) return std::nullopt;
  const Eigen::Vector3d u = p / distance_mm;
  const Eigen::Vector3d v = d.cross(u);
  const double cosine = radius_mm / distance_mm;
  const double sine = std::sqrt(1.0 - cosine * cosine);
  const Eigen::Vector3d reference = d.cross(tool.base_mm);
  CylinderOutline outline;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d n = cosine * u + (k == 0 ? sine : -sine) * v;
    if (n.dot(reference) < 0.0) n = -n;
    outline.planeNormals[k] = n;
    // n · (x, y, 1) = 0 with x = (u − cx) / fx, y = (v − cy) / fy.
    const double a = n.x() / camera.fx_px();
    const double b = n.y() / camera.fy_px();
    const double c = n.z() - a * camera.cx_px() - b * camera.cy_px();
    const double norm = std::hypot(a, b);
    outline.lines[k] = PixelLine{a / norm, b / norm, c / norm};
  }
  return outline;
}

}  // namespace emtrust
