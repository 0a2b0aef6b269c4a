#pragma once

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// The forward-oblique telescope turns about its own axis relative to the camera head. Following
// the paper's references for oblique laparoscopes (Yamaguchi et al. 2004; Feuerstein et al.
// 2007), its turn is read from the Telescope body's pose relative to LapBody against the pose it
// had at camera calibration: the turn T = TelescopeToLapBody · TelescopeToLapBody_ref⁻¹ is a
// rotation by θ about the telescope axis. The oblique optics turn with it, so the camera centre
// and viewing direction move by T; the image sensor stays in the head, so the picture turns back
// by θ about the optical axis (the image rotates about its centre, here the principal point):
//   CameraToLapBody(θ) = T · CameraToLapBody_ref · Rz(−θ).
// θ is signed about the telescope axis taken towards the scene (the side the camera looks to).
struct TelescopeCalibration {
  Rigid3 cameraToLapBody = Rigid3::Identity();     // at the reference angle
  Rigid3 telescopeToLapBody = Rigid3::Identity();  // the reference angle
};

// The telescope's turn θ (rad) from the reference, given TelescopeToLapBody now.
double TelescopeAngle_rad(const TelescopeCalibration& calibration,
                          const Rigid3& telescopeToLapBody);

// CameraToLapBody for the telescope at `telescopeToLapBody`.
Rigid3 CameraToLapBodyAt(const TelescopeCalibration& calibration, const Rigid3& telescopeToLapBody);

}  // namespace emtrust
