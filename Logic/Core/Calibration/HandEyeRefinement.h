#pragma once

#include <vector>

#include "Core/Calibration/HandEyeLoopNoise.h"
#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

struct HandEyeRefinementOptions {
  StationNoise noise;  // weights the loop residuals
  int maxIterations = 50;
};

struct HandEyeRefinement {
  Rigid3 shaftToShaftBody = Rigid3::Identity();
  Rigid3 emTrackerToEmBody = Rigid3::Identity();
  // E, the transmitter body's one pose: estimated by RefineHandEyeStaticTransmitter only.
  Rigid3 emBodyToTracker = Rigid3::Identity();
  double initialCost = 0.0;  // LoopCost (or the static model's cost) at the start
  double finalCost = 0.0;    // LoopCost at the result, never above initialCost
  int iterations = 0;
  bool converged = false;  // false when maxIterations ran out first
};

// Each station's loop-residual whitening (HandEyeLoopNoise.h) at the given X and Y.
std::vector<Matrix6d> LoopWhitenings(const std::vector<HandEyeStation>& stations,
                                     const Rigid3& shaftToShaftBody,
                                     const Rigid3& emTrackerToEmBody, const StationNoise& noise);

// ½ Σᵢ ‖Wᵢ rᵢ‖² over the stations' loop residuals rᵢ (LoopResidual) with fixed whitenings Wᵢ.
double LoopCost(const std::vector<HandEyeStation>& stations, const Rigid3& shaftToShaftBody,
                const Rigid3& emTrackerToEmBody, const std::vector<Matrix6d>& whitenings);

// Joint Levenberg–Marquardt refinement of X and Y over all stations (Ceres), from a close
// start such as the closed form: minimises LoopCost with the whitenings taken at the start,
// which makes it the first-order maximum-likelihood estimate under the trackers' noise.
HandEyeRefinement RefineHandEye(const std::vector<HandEyeStation>& stations,
                                const Rigid3& shaftToShaftBody, const Rigid3& emTrackerToEmBody,
                                const HandEyeRefinementOptions& options = {});

}  // namespace emtrust
