#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
  double firstInlierX_px = 0.0;  // the columns of the leftmost and rightmost inliers: the part
  double lastInlierX_px = 0.0;   // of the line that the image supports

  // y of the line at column x (the line is never steeper than maximumAngle_deg).
  double DepthAt(double x_px) const {
    return pointY_px + (x_px - pointX_px) * directionY / directionX;
  }
};

// The line is the leading edge (half-height point) of the first echo from the top that rises
// above mean + thresholdSigmas * sigma of the image, sampled in every columnStep_px-th column
// and fitted by RANSAC plus least squares; see ReflectorLine.cc.
struct ReflectorLineOptions {
  int columnStep_px = 4;          // every k-th column gives at most one candidate point
  int smoothingHalfWidth_px = 2;  // vertical box filter of 2h+1 rows against speckle
  double thresholdSigmas = 3.0;   // echo threshold: mean + this many sigmas of the image
  double minimumThreshold = 8.0;  // floor of that threshold: a black or flat image has none
  int peakSearch_px = 12;         // how far below the threshold crossing the echo peak is sought
  int topMargin_px = 0;           // rows skipped at the top (transducer ring-down)
  int ransacIterations = 200;
  double inlierDistance_px = 2.0;  // perpendicular distance of an inlier from the line
  int minimumInliers = 20;
  double maximumAngle_deg = 30.0;  // steeper lines are rejected: not a tank bottom or membrane
  std::uint32_t seed = 1;          // RANSAC's random generator: same image, same line
};

// Scratch buffers the detector reuses: with one workspace per stream of same-size frames, a
// detection allocates nothing after the first (except the reason text of a failure).
struct ReflectorLineWorkspace {
  std::vector<std::uint8_t> columns;  // the sampled columns, transposed (column-major)
  std::vector<float> smoothed;        // one smoothed column profile
  std::vector<double> candidateX_px;
  std::vector<double> candidateY_px;
};

// The first strong planar reflector from the top of an 8-bit grayscale B-scan (rows of
// `width` bytes, `stride` bytes apart), robust to speckle and to the reverberation echoes
// below it; nullopt with `*reason` set when there is none.
std::optional<ReflectorLine> DetectReflectorLine(const std::uint8_t* pixels, int width, int height,
                                                 int stride, const ReflectorLineOptions& options,
                                                 std::string* reason);

// The same, with caller-owned scratch buffers.
std::optional<ReflectorLine> DetectReflectorLine(const std::uint8_t* pixels, int width, int height,
                                                 int stride, const ReflectorLineOptions& options,
                                                 std::string* reason,
                                                 ReflectorLineWorkspace& workspace);

}  // namespace emtrust
