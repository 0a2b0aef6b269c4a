#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/EmField/EmFieldScene.h"

namespace emtrust::world {

// When a device samples and when its samples arrive: acquisition at a fixed rate on the true
// clock, each timestamp late by `latency_s` plus Gaussian jitter of RMS `jitter_s` (clamped to
// a third of the period so that timestamps stay in order).
struct StreamClock {
  double rate_Hz = 60.0;
  double latency_s = 0.0;
  double jitter_s = 0.0;
};

// Isotropic tracker noise as manufacturers state it: RMS of the 3D position error and of the
// rotation angle.
struct PoseNoise {
  double position_mm = 0.0;
  double rotation_deg = 0.0;
};

// The EM tracker's reliable volume in transmitter coordinates (the paper's: x 200–360 mm,
// y and z ±150 mm).
struct WorkingVolume {
  Eigen::Vector3d min_mm{200.0, -150.0, -150.0};
  Eigen::Vector3d max_mm{360.0, 150.0, 150.0};
};

// The flexible laparoscopic ultrasound transducer. Frames: `Shaft` (the EM sensor on the rigid
// shaft), `BendBase` (on the shaft axis where the bending section starts, z along the axis
// towards the tip), `BendEnd` (where the bending section ends, z along the rigid tip's axis),
// `Tip` (the EM sensor on the tip), `TipBody` (the evaluation-only optical body on the tip).
// How the bending section really bends. EMTrust's bending model is one constant-curvature arc
// (Core/Geometry/BendingModel); a real transducer's section is not quite one, so the simulator
// can also bend it at a point, or as two arcs of different curvature.
enum class TipShape {
  kArc,          // one constant-curvature arc of bendLength_mm
  kHinge,        // a point joint halfway along bendLength_mm, straight on either side
  kTwoSections,  // two arcs: proximalLengthFraction of the length takes proximalBendShare
};
// "arc", "hinge", "two-sections"; Parse returns false for anything else.
const char* ToString(TipShape shape);
bool ParseTipShape(const std::string& text, TipShape* shape);

struct TransducerGeometry {
  double diameter_mm = 10.0;
  double bendLength_mm = 30.0;  // length of the bending section
  double maxBend_deg = 90.0;    // per steering angle
  TipShape shape = TipShape::kArc;
  double proximalLengthFraction = 0.5;  // kTwoSections
  double proximalBendShare = 0.75;      // kTwoSections: 3 times the distal arc's curvature
  // Cable slack: the tip lags the steering wheels by up to this much per angle, behind the
  // direction the wheel last turned (SceneState::travel).
  double slack_deg = 0.0;
  Rigid3 shaftToBendBase = Rigid3::Identity();
  Rigid3 tipToBendEnd = Rigid3::Identity();
  Rigid3 tipToTipBody = Rigid3::Identity();
};

// The laparoscope: camera head with `LapBody`, a forward-oblique telescope that turns about its
// own axis (fixed in LapBody) and carries the `Telescope` body. `cameraToLapBody` and
// `telescopeToLapBody` hold at telescope angle 0; intrinsics as OpenCV's camera matrix and
// distortion (k1 k2 p1 p2 k3), for the renderer and the truth calibration.
struct LaparoscopeGeometry {
  Eigen::Vector3d telescopeAxisPoint_mm = Eigen::Vector3d::Zero();  // LapBody coordinates
  Eigen::Vector3d telescopeAxis = Eigen::Vector3d::UnitZ();         // unit, towards the scene
  Rigid3 cameraToLapBody = Rigid3::Identity();
  Rigid3 telescopeToLapBody = Rigid3::Identity();
  int width_px = 720;
  int height_px = 576;
  Eigen::Vector2d focalLength_px{620.0, 620.0};
  Eigen::Vector2d principalPoint_px{360.0, 288.0};
  std::array<double, 5> distortion{-0.32, 0.12, 0.0, 0.0, 0.0};
  StreamClock clock{25.0, 0.060, 0.002};  // PAL video through a frame grabber
};

// The B-scan: its pixel frame `Image` (origin at the first pixel, x along columns, y along
// rows) placed on the tip by a rigid ImageToTip and scaled by the pixel spacing.
struct UltrasoundGeometry {
  int width_px = 820;
  int height_px = 616;
  Eigen::Vector2d pixelSpacing_mm{0.08, 0.08};
  Rigid3 imageToTipRigid = Rigid3::Identity();
  StreamClock clock{30.0, 0.080, 0.002};

  // ImageToTip with the pixel spacing: maps pixel (i, j, 0) to Tip millimetres.
  Eigen::Matrix4d ImageToTip() const;
};

// The steel rod of the dynamic distortion (a surgical instrument).
struct RodGeometry {
  double diameter_mm = Rod::kDefaultDiameter_mm;
  double length_mm = 250.0;
  double polarizability_mm3 = Rod::kDefaultPolarizability_mm3;
};

// Everything the simulator needs about the setup: geometry and true calibrations, rates, noise
// and latencies. The seed drives only noise and motion, never these.
struct WorldConfig {
  Rigid3 emBodyToTracker = Rigid3::Identity();    // transmitter placement
  Rigid3 shaftToShaftBody = Rigid3::Identity();   // true hand-eye X
  Rigid3 emTrackerToEmBody = Rigid3::Identity();  // true hand-eye Y
  WorkingVolume volume;
  StreamClock opticalClock{60.0, 0.004, 0.0005};
  PoseNoise opticalNoise{0.4, 0.12};  // per body (the paper's ARTtrack2 figures)
  StreamClock emClock{40.0, 0.035, 0.001};
  PoseNoise emNoise{1.4, 0.5};  // static (the paper's 3D Guidance figures)
  // A fit residual above this makes the EM tracker report the sample invalid (metal touching).
  double maxFitResidual = 0.1;
  TransducerGeometry transducer;
  Plate plate;  // where the plate lies when a scenario puts it there
  RodGeometry rod;
  LaparoscopeGeometry laparoscope;
  UltrasoundGeometry ultrasound;

  Rigid3 EmTrackerToTracker() const { return emBodyToTracker * emTrackerToEmBody; }
};

// The built-in setup (the numbers of PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml and
// of README.md in this folder).
WorldConfig DefaultWorldConfig();

}  // namespace emtrust::world
