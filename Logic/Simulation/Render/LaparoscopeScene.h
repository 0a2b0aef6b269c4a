#pragma once

#include <Eigen/Core>
#include <optional>

namespace emtrust {

// How a tool's surface reflects the laparoscope's light, linear RGB in [0, 1].
struct ToolMaterial {
  Eigen::Vector3d albedo{0.42, 0.44, 0.47};  // diffuse colour
  double specular = 0.75;                    // peak of the highlight, added to all channels
  double shininess = 30.0;                   // Blinn–Phong exponent: the stripe's narrowness

  // Brushed steel: the ultrasound transducer's tip, a steel rod.
  static ToolMaterial Steel() { return {}; }
  // A yellow lacquered pencil, the distractor of the paper's figure 2.
  static ToolMaterial Pencil() { return {Eigen::Vector3d(0.80, 0.62, 0.12), 0.35, 12.0}; }
};

// A straight tool in the Camera frame (mm): a cylinder of `diameter_mm` around the axis from
// `base_mm` along the unit `direction` for `length_mm`, closed by a hemisphere at each end
// (the rounded cap of the transducer at the far end, a rounded joint at the base, which the
// world model normally places outside the view).
struct ToolCylinder {
  static constexpr double kTransducerDiameter_mm = 10.0;  // LAP8-4 (paper, "System Setup")

  Eigen::Vector3d base_mm = Eigen::Vector3d(0.0, 0.0, 80.0);
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double length_mm = 60.0;
  double diameter_mm = kTransducerDiameter_mm;
  ToolMaterial material = ToolMaterial::Steel();

  Eigen::Vector3d end_mm() const { return base_mm + length_mm * direction; }
};

// A passive retro-reflective marker sphere in the Camera frame (mm): the tip body's reference
// marker, which the overlay evaluation (paper, "Overlay") segments in the video. Its glass-bead
// coating sends the light back to where it came from, the lens, so under the laparoscope's
// light it shows as a bright, nearly uniform disc whatever its orientation.
struct MarkerSphere {
  static constexpr double kPassiveSphereDiameter_mm = 11.5;  // NDI's passive spheres

  Eigen::Vector3d centre_mm = Eigen::Vector3d(0.0, 0.0, 80.0);
  double diameter_mm = kPassiveSphereDiameter_mm;
};

// What the laparoscope sees in front of the tissue, all in the Camera frame: the transducer tip,
// a distractor (another instrument with straight edges, which may occlude the tip) and the tip
// body's reference marker. The nearest occludes the others per pixel; a missing one is not
// drawn.
struct LaparoscopeScene {
  std::optional<ToolCylinder> tip;
  std::optional<ToolCylinder> distractor;
  std::optional<MarkerSphere> marker;
};

// What a rendered frame holds, for tests and ground truth: pixels where an object is in front
// (the front-most at ≥ 50 % coverage).
struct LaparoscopeFrameInfo {
  int tipPixels = 0;
  int distractorPixels = 0;
  int markerPixels = 0;
};

}  // namespace emtrust
