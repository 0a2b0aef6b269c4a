#include "Simulation/Render/BScanTruth.h"

#include <algorithm>
#include <cmath>

namespace emtrust {
namespace {

constexpr double kSteepestPlaneCosine = 0.342;  // cos 70°
constexpr double kFlattestWireSine = 0.2;       // sin 12°

bool InImage(const BScanGeometry& g, double x_px, double y_px) {
  return x_px >= 0.0 && y_px >= 0.0 && x_px <= g.width_px - 1.0 && y_px <= g.height_px - 1.0;
}

// Pixel coordinates of a phantom point's projection onto the image plane, and its elevation.
Eigen::Vector3d InImageFrame(const BScanGeometry& g, const Rigid3& imageToPhantom,
                             const Eigen::Vector3d& point_mm) {
  const Eigen::Vector3d local = imageToPhantom.inverse() * point_mm;
  return Eigen::Vector3d(local.x() / g.spacingX_mm, local.y() / g.spacingY_mm, local.z());
}

}  // namespace

// Image points o + x sx ex + y sy ey meet the plane n · (p − q) = 0 where
// y = −(n · (o − q) + x sx n · ex) / (sy n · ey): a line, with n · ey the incidence cosine.
PlaneInImage PlaneCrossing(const BScanGeometry& g, const PhantomPlane& plane,
                           const Rigid3& imageToPhantom) {
  const Eigen::Vector3d n = plane.normal.normalized();
  const Eigen::Vector3d ex = imageToPhantom.linear().col(0);
  const Eigen::Vector3d ey = imageToPhantom.linear().col(1);
  const double incidence = n.dot(ey);
  PlaneInImage line;
  if (std::abs(incidence) < kSteepestPlaneCosine) return line;
  const double offset = n.dot(imageToPhantom.translation() - plane.point_mm);
  line.depthAtLeft_px = -offset / (g.spacingY_mm * incidence);
  line.slope = -g.spacingX_mm * n.dot(ex) / (g.spacingY_mm * incidence);
  line.echo = std::pow(incidence, 4);
  const double left = line.DepthAt_px(0.0);
  const double right = line.DepthAt_px(g.width_px - 1.0);
  line.visible = std::max(left, right) >= 0.0 && std::min(left, right) <= g.height_px - 1.0;
  return line;
}

PointInImage WireCrossing(const BScanGeometry& g, const PhantomWire& wire,
                          const Rigid3& imageToPhantom) {
  const Eigen::Vector3d ez = imageToPhantom.linear().col(2);
  const Eigen::Vector3d d = wire.direction.normalized();
  PointInImage spot;
  const double across = ez.dot(d);  // sine of the wire's angle to the image plane
  if (std::abs(across) < kFlattestWireSine) return spot;
  const double s = ez.dot(imageToPhantom.translation() - wire.point_mm) / across;
  const Eigen::Vector3d pixel = InImageFrame(g, imageToPhantom, wire.point_mm + s * d);
  spot.x_px = pixel.x();
  spot.y_px = pixel.y();
  spot.echo = 1.0;
  spot.visible = InImage(g, spot.x_px, spot.y_px);
  return spot;
}

PointInImage TargetCrossing(const BScanGeometry& g, const PhantomSphere& target,
                            const Rigid3& imageToPhantom) {
  const Eigen::Vector3d pixel = InImageFrame(g, imageToPhantom, target.centre_mm);
  PointInImage spot;
  spot.x_px = pixel.x();
  spot.y_px = pixel.y();
  const double reach_mm = 0.5 * target.diameter_mm + kBeamHalfThickness_mm;
  const double elevation = std::abs(pixel.z()) / reach_mm;
  spot.echo = elevation < 1.0 ? 1.0 - elevation * elevation : 0.0;
  spot.visible = spot.echo > 0.0 && InImage(g, spot.x_px, spot.y_px);
  return spot;
}

BScanTruth TruthOf(const BScanGeometry& geometry, const UltrasoundPhantom& phantom,
                   const Rigid3& imageToPhantom) {
  BScanTruth truth;
  for (const PhantomPlane& plane : phantom.planes) {
    truth.planes.push_back(PlaneCrossing(geometry, plane, imageToPhantom));
  }
  for (const PhantomWire& wire : phantom.wires) {
    truth.wires.push_back(WireCrossing(geometry, wire, imageToPhantom));
  }
  for (const PhantomSphere& target : phantom.targets) {
    truth.targets.push_back(TargetCrossing(geometry, target, imageToPhantom));
  }
  return truth;
}

}  // namespace emtrust
