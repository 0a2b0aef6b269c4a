#pragma once

#include <vector>

#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

// How the calibration models the transmitter's optical body (EmBody) across the stations.
enum class TransmitterModel {
  kAuto,    // kStatic when the measured EmBody poses agree within their noise, else kMoving
  kStatic,  // one true EmBodyToTracker E, estimated with X and Y from all stations' measurements
  kMoving,  // each station's measured EmBodyToTracker taken as that station's own pose
};

const char* NameOf(TransmitterModel model);

// How far the stations' measured EmBodyToTracker E_i scatter about their mean Ē: the chordal
// mean (the rotation nearest in the Frobenius norm to the mean of the R_E,i) with the mean
// translation. Deviations are t_E,i − t̄ and the angle of R̄ᵀ R_E,i, the same convention as the
// optical noise (SyntheticSetup's Perturb): rotation error in the body's axes, position additive.
struct EmBodySpread {
  Rigid3 meanEmBodyToTracker = Rigid3::Identity();
  double rmsPosition_mm = 0.0;  // RMS over the stations of ‖t_E,i − t̄‖
  double rmsRotation_deg = 0.0;
  double maxPosition_mm = 0.0;
  double maxRotation_deg = 0.0;
};

EmBodySpread MeasureEmBodySpread(const std::vector<HandEyeStation>& stations);

// The rule of kAuto. With per-axis variance σ² = RMS²/3 for the stated optical noise, n·RMS²/σ²
// of the deviations is χ² with 3(n − 1) degrees of freedom for a static body, so the measured
// RMS is about √((n−1)/n) of the stated one; 3× is far in that tail for any n ≥ 3 (for n = 3
// it is χ²₆ > 81, probability 10⁻¹⁵, and rarer for larger n) yet leaves room for a tracker whose
// real noise is worse than stated. A single station's deviation beyond 5× the stated RMS (χ²₃ > 75,
// probability 10⁻¹⁵) means a bump as well, even if the RMS hides it. Both position and rotation
// must pass. A bump that moves the body by d between two halves of the session puts every station
// d/2 from the mean, so it is taken for moving once d exceeds 2 · 3 RMS (2.4 mm, 0.72° with the
// paper's figures); smaller bumps stay within a few σ of the noise and are fitted as static. A
// stated noise of zero never passes: a static model cannot weigh measurements said to be exact.
constexpr double kStaticRmsFactor = 3.0;
constexpr double kStaticMaxFactor = 5.0;
bool LooksStatic(const EmBodySpread& spread, const TrackerNoise& opticalNoise);

}  // namespace emtrust
