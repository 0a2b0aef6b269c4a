#pragma once

#include <cstdint>
#include <vector>

namespace emtrust::testing {

// What a synthetic B-scan holds. The reflector's leading edge (its half-height point along a
// column) is at y = depthAtCentre_px + (x - centre) * tan(angle) exactly, by construction.
struct BScanSpec {
  int width = 820;
  int height = 616;
  double depthAtCentre_px = 250.0;
  double angle_deg = 0.0;
  double echoAmplitude = 170.0;  // 0 for no reflector
  double echoThickness_px = 10.0;
  double edgeBlur_px = 1.5;        // Gaussian sigma of the edges, along the column
  double reverberationGain = 0.4;  // the copy at twice the depth, relative to the echo
  int blobs = 8;                   // small bright blobs between the top and the reflector
  double speckleScale = 12.0;      // Rayleigh sigma of the background
  unsigned seed = 1;
};

// Row-major 8-bit image, stride = width.
std::vector<std::uint8_t> MakeBScan(const BScanSpec& spec);

// The truth: y of the reflector's leading edge at column x.
double TrueDepth(const BScanSpec& spec, double x);

}  // namespace emtrust::testing
