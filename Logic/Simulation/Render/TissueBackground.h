#pragma once

#include <cstdint>

#include "Simulation/Render/RayTable.h"
#include "Vision/ImageBuffer.h"

namespace emtrust {

// Paints the abdominal wall behind the tools: smooth reddish tissue with yellowish fatty
// patches and soft darker vessels, lit by the laparoscope's own light (brighter in the centre).
// The texture is a function of the ray, not the pixel, so every image size of one camera shows
// the same tissue; `seed` picks the tissue. README.md gives the numbers.
void PaintTissue(const RayTable& rays, std::uint32_t seed, Rgb8Image& out);

}  // namespace emtrust
