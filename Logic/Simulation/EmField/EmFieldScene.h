#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace emtrust {

// Metal in the EM tracker's field, all geometry in the EmTracker frame (transmitter at the
// origin) in millimetres. README.md in this folder derives the models and their default numbers.

// A large conductive/ferromagnetic plate (an operating table) seen as a half-space: each
// transmitter coil gets an image coil mirrored in the plate's surface. For a high-permeability
// half-space the tangential H vanishes on the surface, which the image m' = κ (2 n nᵀ − I) m at
// the mirrored position gives with κ = (μr − 1)/(μr + 1); a plate of finite size and thickness
// reflects less, so κ is a tuning parameter in [−1, 1] (negative: an eddy-current conductor).
struct Plate {
  static constexpr double kDefaultReflection = 0.1;

  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  // any point on the surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, pointing into the working volume
  double reflection = kDefaultReflection;              // κ
};

// A steel rod (a surgical instrument) near the sensors. The primary field at the rod's point
// nearest the sensor induces a moment α B_primary there, which re-radiates as a dipole.
struct Rod {
  static constexpr double kDefaultDiameter_mm = 10.0;
  // α of a high-permeability sphere of radius a is a³ (README.md); a rod's elongated shape
  // concentrates more flux, taken as an effective sphere with kRodShapeFactor times its volume.
  static constexpr double kRodShapeFactor = 3.0;
  static constexpr double kDefaultPolarizability_mm3 = kRodShapeFactor * (kDefaultDiameter_mm / 2) *
                                                       (kDefaultDiameter_mm / 2) *
                                                       (kDefaultDiameter_mm / 2);

  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero();  // axis end points
  Eigen::Vector3d end_mm = Eigen::Vector3d::UnitX();
  // The induced dipole sits on the axis; a sensor cannot come closer than the rod's surface, so
  // the dipole-to-sensor distance is clamped to at least the radius (no singularity).
  double diameter_mm = kDefaultDiameter_mm;
  double polarizability_mm3 = kDefaultPolarizability_mm3;  // α
};

struct EmFieldScene {
  std::optional<Plate> plate;
  std::vector<Rod> rods;
};

}  // namespace emtrust
