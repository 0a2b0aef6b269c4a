#pragma once

#include <vector>

#include "Core/Calibration/HandEyeRefinement.h"
#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

// Joint maximum-likelihood refinement of X, Y and the transmitter body's one pose
// E = EmBodyToTracker when the transmitter stood still during the session, so that the
// stations' measured E_i are n noisy measurements of E. The negative log-likelihood is
//   ½ Σᵢ ‖Wᵢ r_loop,i(X, Y, E)‖² + ½ Σᵢ ‖W_E r_E,i(E)‖²:
// r_loop,i is LoopResidual with E in place of E_i, whitened by LoopCovariance under
// WithStaticEmBody(noise) (taken at the start, as in RefineHandEye); r_E,i = (t_E,i − t_E;
// log(R_Eᵀ R_E,i)) is a measured E_i against E, and W_E = diag(√3/RMS_t, √3/RMS_r) whitens it
// by the stated optical noise (per-axis σ² = RMS²/3). Compared with RefineHandEye each loop
// loses the transmitter body's noise, ~0.7 mm over the lever arm to the sensor, in exchange for
// 6 more parameters fitted from n measurements.
// `emBodyToTracker` starts E (MeasureEmBodySpread's mean, HandEyeTransmitter.h); the result's
// emBodyToTracker is the estimate. Throws InputError for no stations or a stated EmBody noise
// that is not positive.
HandEyeRefinement RefineHandEyeStaticTransmitter(const std::vector<HandEyeStation>& stations,
                                                 const Rigid3& shaftToShaftBody,
                                                 const Rigid3& emTrackerToEmBody,
                                                 const Rigid3& emBodyToTracker,
                                                 const HandEyeRefinementOptions& options = {});

}  // namespace emtrust
