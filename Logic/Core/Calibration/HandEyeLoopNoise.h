#pragma once

#include <Eigen/Core>

#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The loop T_δ = ShaftToEmTracker⁻¹ · Y⁻¹ · P · X of one station (eq. 1) as a 6-vector: its
// translation (mm) and its rotation vector (rad, angle-axis), both in Shaft axes. Zero when the
// station and the calibration are error free.
Vector6d LoopResidual(const HandEyeStation& station, const Rigid3& shaftToShaftBody,
                      const Rigid3& emTrackerToEmBody);

// Stated RMS noise of each of a station's three measured poses.
struct StationNoise {
  TrackerNoise shaftBody = kPaperOpticalNoise;
  TrackerNoise emBody = kPaperOpticalNoise;
  TrackerNoise shaftSensor = kPaperEmNoise;
};

// First-order covariance of LoopResidual when each optical body and the EM sensor carry their
// tracker's stated RMS noise, read as an isotropic orientation error about the frame's own
// origin and an isotropic position error (as Testing's SyntheticSetup draws them). Write r = (u; v)
// and let σ² per axis be RMS²/3. With l_S the vector from the ShaftBody origin to the Shaft origin
// and l_E the one from the EmBody origin to the Shaft origin, both in Shaft axes:
//   u = −l_S × ω_S + l_E × ω_E + (position errors of all three),  v = ω_S − ω_E − ω_B,
// since a body's rotation error ω moves the shaft point by ω × (lever from the body's origin),
// and the EM sensor's rotation is about the shaft point itself. Hence
//   Σ_uu = (σ²_t,B + σ²_t,S + σ²_t,E) I + σ²_r,S [l_S]×[l_S]×ᵀ + σ²_r,E [l_E]×[l_E]×ᵀ,
//   Σ_vv = (σ²_r,B + σ²_r,S + σ²_r,E) I,   Σ_uv = −σ²_r,S [l_S]× − σ²_r,E [l_E]×,
// with S the shaft body, E the transmitter (EM) body and B the shaft sensor.
// The lever arms matter: ~0.002 rad of optical rotation noise over the ~350 mm from the
// transmitter body to the sensor is ~0.7 mm, half of the EM position noise.
Matrix6d LoopCovariance(const HandEyeStation& station, const Rigid3& shaftToShaftBody,
                        const Rigid3& emTrackerToEmBody, const StationNoise& noise);

// The noise of a loop whose EmBody pose is the static estimate E (HandEyeStaticRefinement.h)
// rather than the station's own measurement: E's error is then a parameter shared by all stations,
// not noise of this station's loop, so LoopCovariance drops the EmBody terms (σ²_t,E, σ²_r,E and
// the lever arm l_E), leaving the shaft body and the EM sensor.
inline StationNoise WithStaticEmBody(StationNoise noise) {
  noise.emBody = {0.0, 0.0};
  return noise;
}

// W with Wᵀ W = covariance⁻¹, so that ‖W r‖² is the squared Mahalanobis size of a residual.
Matrix6d Whitening(const Matrix6d& covariance);

}  // namespace emtrust
