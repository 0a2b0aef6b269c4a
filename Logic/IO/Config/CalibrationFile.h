#pragma once

#include <array>
#include <optional>
#include <string>

#include "Core/Geometry/BendingModel.h"
#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// EMTrust's calibration, as it is stored in a PLUS configuration file (ARCHITECTURE §4):
//   <CoordinateDefinitions>
//     <Transform From="Shaft" To="ShaftBody" Matrix="…" Error="…" Date="…"/>
//     <Transform From="EmTracker" To="EmBody" Matrix="…" Error="…" Date="…"/>
//   </CoordinateDefinitions>
//   <EMTrust DistrustThreshold="…" RotationWeightMmPerDeg="3" RedundancyMethod="Paper"
//            MaxPoseGapSec="0.1"/>
// and, where known, the other calibrations of the setup:
//     <Transform From="Image" To="Tip" Matrix="…"/>     (ultrasound; pixel spacing included)
//     <Transform From="Camera" To="LapBody" Matrix="…"/>  (telescope at its reference angle)
//     <Transform From="Telescope" To="LapBody" Matrix="…"/>  (that reference angle)
//     <Transform From="Tip" To="TipBody" Matrix="…" Error="…"/>  (the evaluation's tip body)
//     <Transform From="BendBase" To="Shaft" Matrix="…"/>, <Transform From="Tip" To="BendEnd" …/>
//   <EMTrustBending LengthMm="…" MinADeg="…" MaxADeg="…" MinBDeg="…" MaxBDeg="…"
//                   ResidualRmsMm="…" ResidualRmsDeg="…" ModelErrorMm="…" (the bending model)
//                   TipNoiseMm="…" TipNoiseDeg="…" TipDistrustThresholdMm="…"
//                   FalseAlarmRate="…" DistrustSource="Tip"    (the tip's distrust, on clean data)
//                   FitRejectionRate="0.001" MaxFusedSigmaMm="2"/>  (when a correction is shown)
//   <EMTrust … TipAxisBaseMm="x y z" TipAxisDirection="x y z"/>   (b and d, Tip coordinates)
//   <EMTrustCamera Width="720" Height="576" FocalLengthPx="fx fy" PrincipalPointPx="cx cy"
//                  Distortion="k1 k2 p1 p2 k3"/>                   (OpenCV's model)
// Either direction of a transform is accepted on reading (PLUS's transform repository does so).
struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  Eigen::Vector2d focalLength_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d principalPoint_px = Eigen::Vector2d::Zero();
  std::array<double, 5> distortion{};  // k1 k2 p1 p2 k3
};

// The flexible tip's bending model (emtrust calibrate bending) with the range its sweep covered
// and its fit residual.
struct BendingCalibrationRecord {
  BendingModel model;
  Bending minimum;
  Bending maximum;
  double residualRms_mm = 0.0;
  double residualRms_deg = 0.0;
  double modelError_mm = 0.0;  // BendingCalibrationResult's: part of every fused tip's σ
  // The raw tip against the model from the shaft's optical pose, on the clean sweep: the noise
  // the per-sample fit weights by, and TipDistrust_mm's threshold at the stated false-alarm rate.
  double tipNoise_mm = 2.0;
  double tipNoise_deg = 0.7;
  std::optional<double> tipDistrustThreshold_mm;
  double falseAlarmRate = 0.01;
  DistrustSource distrustSource = DistrustSource::kTip;
  // An estimate of the tip fits the model when its χ² tests pass at this false-rejection rate;
  // CORRECTED only when the fused tip's 1-σ is at most maxFusedSigma_mm (TipEstimatorSettings).
  double fitRejectionRate = 1e-3;
  double maxFusedSigma_mm = 2.0;
};

struct EMTrustCalibration {
  std::optional<Rigid3> shaftToShaftBody;   // hand-eye X
  std::optional<Rigid3> emTrackerToEmBody;  // hand-eye Y
  std::optional<double> shaftToShaftBodyError_mm;
  std::optional<double> emTrackerToEmBodyError_mm;
  std::optional<double> distrustThreshold;
  double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg;
  RedundancyMethod redundancyMethod = RedundancyMethod::kPaper;
  double maxPoseGap_s = 0.1;
  std::optional<Eigen::Vector3d> tipAxisBase_mm;    // b
  std::optional<Eigen::Vector3d> tipAxisDirection;  // d, unit, towards the tip
  std::optional<Eigen::Matrix4d> imageToTip;        // rotation times pixel spacing, translation
  std::optional<Rigid3> cameraToLapBody;
  std::optional<Rigid3> telescopeToLapBody;  // the telescope's pose at camera calibration
  std::optional<CameraIntrinsics> camera;
  // The optical tip body's pose on the tip sensor (`emtrust calibrate tipbody`): the ground
  // truth of an evaluation, TipBodyToTracker · TipToTipBody (Feuerstein 2008, figure 5).
  std::optional<Rigid3> tipToTipBody;
  std::optional<double> tipToTipBodyError_mm;
  std::optional<BendingCalibrationRecord> bending;
};

// Reads what is present; throws InputError naming the file, element and attribute for a
// transform that is not rigid or a parameter that is not valid.
EMTrustCalibration ReadCalibration(const PlusConfiguration& configuration);

// Writes what is set into `configuration`, keeping everything else in it.
void WriteCalibration(const EMTrustCalibration& calibration, PlusConfiguration* configuration);

// The distrust monitor's settings; throws InputError naming `source` when X, Y or the threshold
// is missing (a file from `emtrust calibrate handeye` has all three).
DistrustSettings MakeDistrustSettings(const EMTrustCalibration& calibration,
                                      const std::string& source);

// The tip estimator's settings from the bending calibration, or none without one. A file
// without a tip threshold (a model not yet checked on clean data) leaves the state to δ.
std::optional<TipEstimatorSettings> MakeTipEstimatorSettings(const EMTrustCalibration& calibration);

// Local time as PLUS writes calibration dates: "YYYY.MM.DD HH:MM:SS".
std::string PlusDateNow();

}  // namespace emtrust
