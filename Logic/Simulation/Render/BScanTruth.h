#pragma once

#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/Render/UltrasoundPhantom.h"

namespace emtrust {

// Where a plane cuts the B-scan: the line y = depthAtLeft_px + slope · x in pixels, which is
// the leading edge (half height) of the rendered echo. Not visible when the plane is too steep
// for a specular echo to return (its normal more than 70° from the beam) or misses the image.
struct PlaneInImage {
  bool visible = false;
  double depthAtLeft_px = 0.0;  // y at x = 0
  double slope = 0.0;           // dy / dx
  double echo = 0.0;            // relative strength in [0, 1]: cos⁴ of the incidence angle
  double DepthAt_px(double x_px) const { return depthAtLeft_px + slope * x_px; }
};

// Where a wire or a bead appears: the pixel of its centre, the rendered spot's peak. A wire
// nearly parallel to the image plane (within 12°) is not drawn; a bead is drawn while the
// image plane passes within its radius plus the beam's half thickness.
struct PointInImage {
  bool visible = false;
  double x_px = 0.0;
  double y_px = 0.0;
  double echo = 0.0;  // relative strength in [0, 1]
};

struct BScanTruth {
  std::vector<PlaneInImage> planes;  // in the phantom's order
  std::vector<PointInImage> wires;
  std::vector<PointInImage> targets;
};

// The elevation beam's half thickness: a bead this far beside the plane still echoes.
constexpr double kBeamHalfThickness_mm = 1.0;

PlaneInImage PlaneCrossing(const BScanGeometry& geometry, const PhantomPlane& plane,
                           const Rigid3& imageToPhantom);
PointInImage WireCrossing(const BScanGeometry& geometry, const PhantomWire& wire,
                          const Rigid3& imageToPhantom);
PointInImage TargetCrossing(const BScanGeometry& geometry, const PhantomSphere& target,
                            const Rigid3& imageToPhantom);

// All of them, for calibration tests: what a perfect detector would find in the B-scan.
BScanTruth TruthOf(const BScanGeometry& geometry, const UltrasoundPhantom& phantom,
                   const Rigid3& imageToPhantom);

}  // namespace emtrust
