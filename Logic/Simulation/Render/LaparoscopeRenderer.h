#pragma once

#include <cstdint>

#include "Simulation/Render/LaparoscopeScene.h"
#include "Simulation/Render/RayTable.h"
#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"

namespace emtrust {

// Renders laparoscope frames (8-bit RGB, byte order red, green, blue) of the scene seen
// through a CameraModel, lens distortion included, by inverse mapping: each output pixel's ray
// (precomputed once in a RayTable) is intersected analytically with the tools and the marker,
// in front of a tissue background painted once per renderer. The light sits at the lens, as a
// laparoscope's fibre-optic light does: on the tools Lambert shading plus a Blinn–Phong
// highlight that runs as a stripe along a cylinder; the retro-reflective marker glows nearly
// uniformly. Edges are antialiased by their exact coverage, so a silhouette's 50 % point is the
// analytic outline (CylinderOutline.h; a sphere's is the cone tangent to it) to a small fraction
// of a pixel.
//
//   LaparoscopeRenderer renderer(CameraModel::DefaultLaparoscope(), seed);
//   Rgb8Image frame;                      // reused: no allocation after the first frame
//   renderer.Render(scene, frame);        // scene in Camera coordinates, mm
//
// For another image size, give CameraModel::Scaled(width, height). Building a renderer costs
// tens of milliseconds (the ray table and the tissue); Render is const and allocates nothing
// once `out` has the camera's size, so one renderer may serve several threads.
class LaparoscopeRenderer {
 public:
  LaparoscopeRenderer(const CameraModel& camera, std::uint32_t seed);

  const CameraModel& camera() const { return rays_.camera(); }

  // The tissue alone, as every frame starts.
  const Rgb8Image& background() const { return background_; }

  LaparoscopeFrameInfo Render(const LaparoscopeScene& scene, Rgb8Image& out) const;

 private:
  RayTable rays_;
  Rgb8Image background_;
};

}  // namespace emtrust
