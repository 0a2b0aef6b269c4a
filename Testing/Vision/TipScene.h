#pragma once

#include <Eigen/Core>

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/Render/LaparoscopeScene.h"

namespace emtrust::testing {

// A rendered view of the transducer tip with ground truth, shared by the vision correction's
// tests and benchmark. The tip axis in Tip coordinates is the simulator's (b 5.85 mm off the
// sensor, d along its z); the camera sits somewhere in the Tracker frame.
struct TipView {
  Eigen::Vector3d tipAxisBase_mm{5.85, 0.0, 0.0};
  Eigen::Vector3d tipAxisDirection = Eigen::Vector3d::UnitZ();
  Rigid3 cameraToTracker = Rigid3::Identity();
  Rigid3 tipToCamera = Rigid3::Identity();  // the truth

  Rigid3 TipToTracker() const { return cameraToTracker * tipToCamera; }
  // The true tip as the renderer draws it: the straight part from 60 mm behind b to 50 mm
  // ahead of it (the rounded end there).
  ToolCylinder Tool() const;
  // The tool rigidly moved by `motion` (Camera coordinates), e.g. bent away.
  ToolCylinder ToolMovedBy(const Rigid3& motion) const;
};

// The tip entering from the right towards the centre, ~90 mm from the lens; b in view.
TipView SampleTipView();

// An EM pose of the tip in error by `rotation_deg` about `rotationAxis` (Camera axes, through
// b) and by `translation_mm` (Camera axes): TipToTracker as the EM chain would report it.
Rigid3 DistortedTipToTracker(const TipView& view, const Eigen::Vector3d& rotationAxis,
                             double rotation_deg, const Eigen::Vector3d& translation_mm);

// The errors of a tip pose against the truth, measured on the tip axis: the angle between the
// axes, and the distance of the pose's base point from the true axis line, in total and split
// into the part along the camera's lateral direction (which the image can see) and the rest.
struct AxisError {
  double angle_deg = 0.0;
  double distance_mm = 0.0;
  double lateral_mm = 0.0;
};
AxisError AxisErrorOf(const TipView& view, const Rigid3& tipToTracker);

}  // namespace emtrust::testing
