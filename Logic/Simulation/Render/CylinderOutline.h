#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "Simulation/Render/LaparoscopeScene.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// A straight line a·u + b·v + c = 0 in undistorted pixel coordinates, (a, b) a unit normal:
// a·u + b·v + c is the signed distance of (u, v) from it in pixels.
struct PixelLine {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double SignedDistance_px(double u, double v) const { return a * u + b * v + c; }
};

// The analytic outline of a tool's cylinder as the camera sees it: the two planes through the
// camera centre tangent to the cylinder, and their image lines in the undistorted image, which
// the vision-based correction's edges (Canny + Hough on the undistorted frame) should match.
// Each plane's unit normal n is oriented as the paper does (n · (d × b) > 0), so n · b, the
// base point's distance from the plane (paper eq. 9), is +radius for one edge and −radius for
// the other.
struct CylinderOutline {
  std::array<Eigen::Vector3d, 2> planeNormals;
  std::array<PixelLine, 2> lines;
};

// nullopt when the camera centre is inside the cylinder (no tangent planes).
std::optional<CylinderOutline> OutlineOf(const ToolCylinder& tool, const CameraModel& camera);

}  // namespace emtrust
