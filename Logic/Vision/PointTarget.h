#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace emtrust {

// A small bright target in a B-scan (a bead, a sensor tip in the water bath), in pixels: image
// x to the right, y down, origin at the first pixel's centre.
struct PointTarget {
  double x_px = 0.0;
  double y_px = 0.0;
  double contrast = 0.0;  // spot mean minus surround mean, in grey levels
};

struct PointTargetOptions {
  int spotRadius_px = 2;        // half-width of the box the spot is averaged over
  int surroundRadius_px = 7;    // half-width of the box its surround is averaged over
  double minimumContrast = 25;  // grey levels: a weaker spot is speckle
};

// Scratch buffers reused across frames.
struct PointTargetWorkspace {
  std::vector<std::uint32_t> integral;  // summed-area table of the search window
};

// The brightest compact spot within `searchRadius_px` of (centreX_px, centreY_px) in an 8-bit
// B-scan (rows of `width` bytes, `stride` apart): the pixel whose box mean most exceeds the mean
// of its surround box (a spot scores higher than a line through it, whose surround holds part of
// the line), refined to sub-pixel by the centroid of its above-surround brightness. nullopt with
// `*reason` when the window is outside the image or no spot reaches minimumContrast.
std::optional<PointTarget> DetectPointTarget(const std::uint8_t* pixels, int width, int height,
                                             int stride, double centreX_px, double centreY_px,
                                             double searchRadius_px,
                                             const PointTargetOptions& options, std::string* reason,
                                             PointTargetWorkspace& workspace);

}  // namespace emtrust
