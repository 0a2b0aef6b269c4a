#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace emtrust {

// A capsule (the points within `radius_mm` of the segment from `start_mm` along the unit `axis`
// for `length_mm`) in the Camera frame, traced by rays from the camera centre.
struct Capsule {
  Eigen::Vector3d start_mm;
  Eigen::Vector3d axis;
  double length_mm;
  double radius_mm;
};

// One ray's view of a capsule. Coverage is the fraction of the pixel the capsule covers,
// from the signed distance of the ray to the surface measured in pixels at that depth: 0.5
// exactly on the silhouette, so the 50 % point of a rendered edge is the analytic outline.
struct CapsuleSample {
  double coverage = 0.0;
  double depth_mm = 0.0;  // z of the surface point (or of the nearest approach near an edge)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward unit normal there
};

// Traces the ray (x, y, 1) of an undistorted normalised pixel; `focal_px` turns millimetres at
// depth z into pixels (f / z). Returns false when the ray passes more than a pixel away.
inline bool TraceCapsule(const Capsule& c, double x, double y, double focal_px,
                         CapsuleSample* sample) {
  const Eigen::Vector3d d(x, y, 1.0);
  const Eigen::Vector3d w = -c.start_mm;  // camera centre relative to the segment start
  const double dd = d.squaredNorm();
  const double da = d.dot(c.axis);
  const double dw = d.dot(w);
  const double aw = c.axis.dot(w);
  // Nearest approach of the ray's line to the axis line, then clamped onto the segment.
  const double denominator = dd - da * da;
  double t = denominator > 1e-12 * dd ? (aw * da - dw) / denominator : -dw / dd;
  const double s = std::clamp(aw + t * da, 0.0, c.length_mm);
  t = (s * da - dw) / dd;
  if (!(t > 0.0)) return false;  // behind the camera (and NaN rays of the table)
  const Eigen::Vector3d offset = w + t * d - s * c.axis;
  const double distance_mm = offset.norm();
  const double signedDistance_px = (distance_mm - c.radius_mm) * focal_px / t;
  if (signedDistance_px >= 0.5) return false;
  sample->coverage = std::min(1.0, 0.5 - signedDistance_px);
  if (distance_mm >= c.radius_mm) {  // the fringe outside the silhouette: its grazing normal
    sample->depth_mm = t;
    sample->normal = offset / distance_mm;
    return true;
  }
  // Inside: the entry point, on the cylinder if its axial position lies on the segment, else
  // on the hemisphere at the nearer end.
  const Eigen::Vector3d dPerp = d - da * c.axis;
  const Eigen::Vector3d wPerp = w - aw * c.axis;
  const double a2 = dPerp.squaredNorm();
  const double b2 = dPerp.dot(wPerp);
  const double c2 = wPerp.squaredNorm() - c.radius_mm * c.radius_mm;
  const double discriminant = b2 * b2 - a2 * c2;
  double end_mm = da > 0.0 ? 0.0 : c.length_mm;  // looking along the axis: the nearer end
  if (a2 > 1e-12 && discriminant >= 0.0) {
    const double tHit = (-b2 - std::sqrt(discriminant)) / a2;
    const double sHit = aw + tHit * da;
    if (sHit >= 0.0 && sHit <= c.length_mm) {
      sample->depth_mm = tHit;
      sample->normal = (w + tHit * d - sHit * c.axis) / c.radius_mm;
      return true;
    }
    end_mm = sHit < 0.0 ? 0.0 : c.length_mm;
  }
  const Eigen::Vector3d toCentre = w - end_mm * c.axis;  // camera centre relative to the end
  const double bs = d.dot(toCentre);
  const double cs = toCentre.squaredNorm() - c.radius_mm * c.radius_mm;
  const double tSphere = (-bs - std::sqrt(std::max(0.0, bs * bs - dd * cs))) / dd;
  sample->depth_mm = tSphere;
  sample->normal = (toCentre + tSphere * d).normalized();
  return true;
}

}  // namespace emtrust
