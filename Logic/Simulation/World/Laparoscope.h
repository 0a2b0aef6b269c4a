#pragma once

#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// The telescope turned by `angle_rad` about its axis, relative to the camera head: a rotation of
// LapBody about the axis line (LapBody coordinates).
Rigid3 TelescopeTurn(const LaparoscopeGeometry& lap, double angle_rad);

// TelescopeToLapBody with the telescope turned by `angle_rad`.
Rigid3 TelescopeToLapBody(const LaparoscopeGeometry& lap, double angle_rad);

// CameraToLapBody with the telescope turned by `angle_rad`. The oblique optics turn with the
// telescope, so the viewing direction sweeps a cone about the axis; the image sensor stays in
// the head, so the picture turns back by the same angle about the optical axis (the horizon
// stays where the head holds it).
Rigid3 CameraToLapBody(const LaparoscopeGeometry& lap, double angle_rad);

// The LapBodyToTracker that puts the camera (telescope at `telescope_rad`) at `eye_mm` looking
// at `target_mm` (Tracker coordinates), with the image's up direction as near `up` as it goes.
Rigid3 LapBodyLookingAt(const LaparoscopeGeometry& lap, double telescope_rad,
                        const Eigen::Vector3d& eye_mm, const Eigen::Vector3d& target_mm,
                        const Eigen::Vector3d& up);

}  // namespace emtrust::world
