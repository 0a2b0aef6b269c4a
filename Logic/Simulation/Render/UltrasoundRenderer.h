#pragma once

#include <cstdint>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Simulation/Render/BScanTruth.h"
#include "Simulation/Render/SpeckleTile.h"
#include "Simulation/Render/UltrasoundPhantom.h"
#include "Vision/ImageBuffer.h"

namespace emtrust {

// Renders 8-bit B-scans of a phantom: Rayleigh speckle that weakens with depth, and the echoes
// of what cuts the image plane — a plane as a bright line (its leading edge on the analytic
// line) with a weaker shadowed region and reverberations at two and three times its depth
// below, a wire as a bright spot with a comet tail of decaying echoes under it, a bead as a
// bright dot. Where each appears is BScanTruth (TruthOf gives it for a pose); README.md gives
// the numbers.
//
//   UltrasoundRenderer renderer(BScanGeometry{}, phantom, seed);
//   Gray8Image bscan;                            // reused: no allocation after the first
//   renderer.Render(imageToPhantom, bscan);      // Image frame (mm, see BScanGeometry) → Phantom
//
// The speckle is a window of a precomputed tile chosen by hashing the pose with the seed:
// the same pose gives the same image, as a still probe over still tissue does, and any move
// decorrelates it. Render is const and allocates nothing once `out` has the geometry's size.
class UltrasoundRenderer {
 public:
  UltrasoundRenderer(const BScanGeometry& geometry, UltrasoundPhantom phantom, std::uint32_t seed);

  const BScanGeometry& geometry() const { return geometry_; }
  const UltrasoundPhantom& phantom() const { return phantom_; }

  void Render(const Rigid3& imageToPhantom, Gray8Image& out) const;

  BScanTruth Truth(const Rigid3& imageToPhantom) const {
    return TruthOf(geometry_, phantom_, imageToPhantom);
  }

 private:
  void AddPlaneEchoes(const PlaneInImage& plane, Gray8Image& out) const;
  void AddSpot(double x_px, double y_px, double sigmaX_px, double sigmaY_px, double amplitude,
               Gray8Image& out) const;

  BScanGeometry geometry_;
  UltrasoundPhantom phantom_;
  std::uint32_t seed_;
  SpeckleTile speckle_;
  std::vector<float> rowGain_;        // speckle level × depth attenuation, per row
  std::vector<float> echoProfile_;    // a plane's echo along the beam, kProfileSteps per pixel
  double echoProfileStart_px_ = 0.0;  // offset of echoProfile_[0] from the leading edge
};

}  // namespace emtrust
