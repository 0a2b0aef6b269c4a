#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "Core/Calibration/HandEyeStation.h"
#include "Core/Calibration/HandEyeTransmitter.h"

namespace emtrust::testing {

// Hand-eye methods compared on the same synthetic stations: ours, and OpenCV 4.6's as
// baselines. Shared by the accuracy test and the benchmark.
enum class HandEyeMethod {
  kEmTrustStatic,      // CalibrateHandEye as a user calls it (kAuto: static on these stations)
  kEmTrust,            // CalibrateHandEye with TransmitterModel::kMoving (per-station EmBody)
  kEmTrustClosedForm,  // SolveHandEyeClosedForm alone
  kOpenCvTsai,
  kOpenCvPark,
  kOpenCvHoraud,
  kOpenCvAndreff,
  kOpenCvDaniilidis,
  kOpenCvShah,  // calibrateRobotWorldHandEye, which estimates X and Y together
};

const std::vector<HandEyeMethod>& AllHandEyeMethods();
bool IsOpenCv(HandEyeMethod method);
std::string NameOf(HandEyeMethod method);

// X = ShaftToShaftBody by `method`; all NaN when the method fails (OpenCV throws or returns
// NaN on some inputs), so that failures are counted rather than hidden.
Rigid3 EstimateShaftToShaftBody(HandEyeMethod method, const std::vector<HandEyeStation>& stations);

// OpenCV's calibrateHandEye solves A X = X B with A from gripper2base motions and B from
// target2cam motions, X = cam2gripper, and gripper2base_i · cam2gripper · target2cam_i constant.
// Ours is P_i · X · B_i⁻¹ = Y constant, so gripper = ShaftBody, base = EmBody
// (gripper2base = P_i), cam = Shaft (cam2gripper = X), target = EmTracker
// (target2cam = B_i⁻¹ = EmTrackerToShaft).
Rigid3 OpenCvHandEye(const std::vector<HandEyeStation>& stations, int cvMethod);

// OpenCV's calibrateRobotWorldHandEye solves world2cam_i · base2world = gripper2cam ·
// base2gripper_i. Ours is P_i · X = Y · B_i: world = ShaftBody, cam = EmBody (world2cam = P_i),
// base = Shaft (base2world = X), gripper = EmTracker (gripper2cam = Y, base2gripper = B_i).
void OpenCvRobotWorldHandEye(const std::vector<HandEyeStation>& stations, Rigid3* shaftToShaftBody,
                             Rigid3* emTrackerToEmBody);

struct AccuracyStudy {
  int trials = 200;
  int stations = 20;
  double maxRotation_rad = 0.0;  // ≥ π: any orientation
  std::uint64_t seed = 1;
};

// Distribution of one method's X error over a study's trials. Failed trials (NaN) count as
// infinitely wrong in the percentiles.
struct MethodAccuracy {
  std::string name;
  HandEyeMethod method = HandEyeMethod::kEmTrust;
  double medianTranslation_mm = 0.0;
  double p90Translation_mm = 0.0;
  double medianRotation_deg = 0.0;
  double p90Rotation_deg = 0.0;
  int nanCount = 0;
};

// Each trial: a fresh SyntheticSetup and `study.stations` noisy stations (paper noise). The
// transmitter is static as in a real session: one true EmBodyToTracker per setup, measured with
// independent optical noise at each station. Every method gets each station's own measured poses.
std::vector<MethodAccuracy> RunAccuracyStudy(const AccuracyStudy& study,
                                             const std::vector<HandEyeMethod>& methods);

// The best any unbiased estimator can do on the study's trials (Cramér–Rao): per trial, the
// inverse Fisher information (at the truth, the loop residuals with LoopCovariance) sampled 50
// times with a fixed seed. kMoving: of X and Y (12 parameters) when each station's EmBody pose is
// its own, the bound for estimators that ignore that the transmitter stood still. kStatic: of X,
// Y and the one EmBody pose E (18), with the loops free of EmBody noise and the n measurements
// of E added, the bound for these static-transmitter stations. The method field is meaningless
// here and nanCount is 0.
MethodAccuracy CramerRaoBound(const AccuracyStudy& study,
                              TransmitterModel model = TransmitterModel::kMoving);

// Best (smallest) median X translation error among the OpenCV methods in `accuracies`.
const MethodAccuracy& BestOpenCv(const std::vector<MethodAccuracy>& accuracies);

std::string FormatAccuracyTable(const AccuracyStudy& study,
                                const std::vector<MethodAccuracy>& accuracies);

}  // namespace emtrust::testing
