#pragma once

#include <Eigen/Core>
#include <vector>

namespace emtrust {

// The B-scan's pixel grid. Pixel (u, v) is centred at the Image-frame point
// (u · spacingX_mm, v · spacingY_mm, 0): origin at the top-left pixel, x to the right (lateral),
// y down (depth, away from the transducer), z = x × y (elevation). ImageToTip and the
// ImageToPhantom given to the renderer are rigid maps of those millimetre points.
struct BScanGeometry {
  int width_px = 640;
  int height_px = 480;
  double spacingX_mm = 0.1;
  double spacingY_mm = 0.1;
};

// A thin wire (N-wire phantoms, cross-wire calibration): a line through point_mm along the
// unit direction.
struct PhantomWire {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// A planar reflector: a membrane or a water-tank bottom.
struct PhantomPlane {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
};

// A small bead: a point target.
struct PhantomSphere {
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();
  double diameter_mm = 1.5;
};

// What the transducer images, all in the Phantom frame (mm), in a uniformly scattering medium.
struct UltrasoundPhantom {
  std::vector<PhantomPlane> planes;
  std::vector<PhantomWire> wires;
  std::vector<PhantomSphere> targets;
};

}  // namespace emtrust
