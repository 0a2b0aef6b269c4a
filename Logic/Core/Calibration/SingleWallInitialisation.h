#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Core/Calibration/SingleWallObservation.h"

namespace emtrust {

struct SingleWallStart {
  ScaledImagePose image;
  Plane wall;  // in the reference frame
};

// A start for the single-wall calibration without any prior guess, by lifting the bilinear
// wall constraint into a linear one.
//
// A line point q = (u, v) of observation i lies on the wall: n·(R_i (M q + t) + p_i) − d = 0,
// with (R_i, p_i) = tipToReference, M = R_image [s_x e_x, s_y e_y] (3x2: the image axes scaled
// by the pixel size), t the image origin in Tip, and (n, d) the wall. The products n_j M_lk
// (18), n_j t_l (9), n (3) and d (1) enter linearly, so every point gives one homogeneous linear
// equation in 31 unknowns; the least-squares null vector of all of them (SVD, after scaling
// pixels and millimetres to unit size) is the lifted solution, from which n comes directly and
// M = nᵀ W, t = nᵀ V follow because |n| = 1. The first two columns of M, orthonormalised, give
// R_image, and their lengths the spacing. Not statistically optimal (noise enters the products
// unevenly), which the refinement then fixes.
//
// nullopt with `*reason` when the null space is not one-dimensional (the motion does not
// determine the calibration) or the solution is unusable.
std::optional<SingleWallStart> InitialiseSingleWall(
    const std::vector<SingleWallObservation>& observations, std::string* reason);

// The same made robust to wrong lines (a reverberation or a holder taken for the wall): least
// median of squares over the linear starts of all observations and of `subsets` seeded random
// subsets of `subsetSize`, scored by the median wall distance of all observations' points. Takes
// up to half the observations being wrong.
std::optional<SingleWallStart> InitialiseSingleWallRobustly(
    const std::vector<SingleWallObservation>& observations, std::string* reason, int subsets = 60,
    int subsetSize = 24, unsigned seed = 1);

// The median of the observations' points' absolute wall distances under `start`.
double MedianWallDistance_mm(const std::vector<SingleWallObservation>& observations,
                             const SingleWallStart& start);

}  // namespace emtrust
