#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace emtrust {

// A straight bright reflector in a B-scan (water-tank bottom, calibration membrane), in pixels:
// image x to the right, y down, origin at the first pixel's centre.
struct ReflectorLine {
  double pointX_px = 0.0;  // a point on the line (the inliers' centroid)
  double pointY_px = 0.0;
  double directionX = 1.0;  // unit direction
  double directionY = 0.0;
  double depthAtCentre_px = 0.0;  // y where the line crosses the image's middle column
  int inliers = 0;
  double rmsResidual_px = 0.0;
};

struct ReflectorLineOptions {
  // Set by the implementation; see ReflectorLine.cc.
  int minimumInliers = 20;
};

// The first strong planar reflector from the top of an 8-bit grayscale B-scan (rows of
// `width` bytes, `stride` bytes apart), robust to speckle and to the reverberation echoes
// below it; nullopt with `*reason` set when there is none.
std::optional<ReflectorLine> DetectReflectorLine(const std::uint8_t* pixels, int width,
                                                 int height, int stride,
                                                 const ReflectorLineOptions& options,
                                                 std::string* reason);

}  // namespace emtrust
