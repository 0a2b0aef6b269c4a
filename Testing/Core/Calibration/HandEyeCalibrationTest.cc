#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "Core/Calibration/HandEyeCalibration.h"
#include "Core/Geometry/InputError.h"
#include "HandEyeTestStations.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using ::testing::HasSubstr;
using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

void ExpectNoiseFreeRecovery(const SyntheticSetup& setup,
                             const std::vector<HandEyeStation>& stations) {
  const HandEyeResult result = CalibrateHandEye(stations);
  EXPECT_TRUE(PosesNear(result.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9));
  EXPECT_TRUE(PosesNear(result.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9));
  EXPECT_LT(result.distrustThreshold, 1e-8);
}

TEST(HandEyeCalibrationTest, NoiseFreeStationsGiveTheTruth) {
  for (double maxRotation_rad : {RadFromDeg(30.0), kPi}) {
    for (int seed = 1; seed <= 10; ++seed) {
      Random random(seed);
      const SyntheticSetup setup = SyntheticSetup::Make(random);
      ExpectNoiseFreeRecovery(setup, setup.Stations(random, 20, maxRotation_rad, true));
    }
  }
}

TEST(HandEyeCalibrationTest, NoiseFreeStationsWithHalfTurnMotionsGiveTheTruth) {
  for (double halfTurn_deg : {178.0, 179.99, 180.0}) {
    Random random(51);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    ExpectNoiseFreeRecovery(setup,
                            testing::StationsWithHalfTurns(random, setup, 8, 4, halfTurn_deg));
  }
}

// Squared RMS (mm²) of a station's loop translation from the stated noise: EM 1.4², two
// optical bodies 0.4² each, and each body's 0.12° rotation noise over its lever arm to the
// sensor (an isotropic rotation error moves a point at distance d by ⅔ σ² d² on average).
// With a static transmitter the EmBody terms leave the loop (WithStaticEmBody).
double LoopTranslationVariance_mm2(const SyntheticSetup& setup, const HandEyeStation& station,
                                   bool staticTransmitter = false) {
  const double opticalRotation_rad = RadFromDeg(0.12);
  const double armShaftBody = setup.shaftToShaftBody.translation().norm();
  const double armEmBody =
      staticTransmitter ? 0.0
                        : (setup.emTrackerToEmBody * station.shaftToEmTracker).translation().norm();
  return 1.4 * 1.4 + (staticTransmitter ? 1 : 2) * 0.4 * 0.4 +
         2.0 / 3.0 * opticalRotation_rad * opticalRotation_rad *
             (armShaftBody * armShaftBody + armEmBody * armEmBody);
}

// Squared RMS (deg²) of the loop rotation: EM 0.5², two optical bodies 0.12² each.
constexpr double kLoopRotationVariance_deg2 = 0.5 * 0.5 + 2 * 0.12 * 0.12;
constexpr double kStaticLoopRotationVariance_deg2 = 0.5 * 0.5 + 0.12 * 0.12;

// Predicted RMS of X's errors from the stated noise, by the linearised station equations.
// Translation: R_P,i x − y = R_Y b_i − p_i + n_i with n_i of per-axis variance σ²; least squares
// over (x, y) leaves for x the information n (I − R̄ᵀR̄), R̄ the mean of the R_P,i, so the RMS
// of ‖x error‖ is σ √trace((n (I − R̄ᵀR̄))⁻¹), σ² a third of the loop translation variance.
// Rotation likewise with the R_B,i and the loop rotation variance. This ignores that the two
// parts share X and Y (the other part's errors add a little to each), hence the factor below.
// Static transmitter: the loops carry no EmBody noise, and the error D of the estimated E does
// not reach X at all: P'ᵢ = D Pᵢ turns Pᵢ X = Y Bᵢ into P'ᵢ X = (D Y) Bᵢ, absorbed by Y. So X's
// prediction is the same formula with the EmBody terms dropped from the loop variances.
struct PredictedRms {
  double translation_mm;
  double rotation_deg;
};

PredictedRms PredictRms(const SyntheticSetup& setup, const std::vector<HandEyeStation>& stations,
                        bool staticTransmitter) {
  const double n = static_cast<double>(stations.size());
  Eigen::Matrix3d meanP = Eigen::Matrix3d::Zero(), meanB = Eigen::Matrix3d::Zero();
  double translationVariance = 0.0;
  for (const HandEyeStation& s : stations) {
    meanP += ShaftBodyToEmBody(s).linear() / n;
    meanB += s.shaftToEmTracker.linear().transpose() / n;
    translationVariance += LoopTranslationVariance_mm2(setup, s, staticTransmitter) / 3.0 / n;
  }
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d translationInfo = n * (identity - meanP.transpose() * meanP);
  const Eigen::Matrix3d rotationInfo = n * (identity - meanB * meanB.transpose());
  return {std::sqrt(translationVariance * translationInfo.inverse().trace()),
          std::sqrt(
              (staticTransmitter ? kStaticLoopRotationVariance_deg2 : kLoopRotationVariance_deg2) /
              3.0 * rotationInfo.inverse().trace())};
}

struct ErrorRms {
  double translation;  // RMS over the seeds of error / predicted RMS
  double rotation;
  double translation_mm;  // RMS over the seeds of the X translation error
  double predicted_mm;    // RMS over the seeds of the predicted RMS
};

// Over 30 seeds, the RMS of error / predicted RMS must be near 1 (allowed up to 1.5) and no
// single error beyond 3.5 predicted RMS (‖error‖ / RMS of a 3D Gaussian exceeds 2.3 once in
// 1000).
ErrorRms ExpectWithinTheNoiseBound(double maxRotation_rad, TransmitterModel model) {
  HandEyeOptions options;
  options.transmitter = model;
  const bool staticTransmitter = model == TransmitterModel::kStatic;
  double sumTranslation = 0.0, sumRotation = 0.0, sum_mm2 = 0.0, predicted_mm2 = 0.0;
  constexpr int kSeeds = 30;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 20, maxRotation_rad, false);
    const HandEyeResult result = CalibrateHandEye(stations, options);
    const PredictedRms predicted = PredictRms(setup, stations, staticTransmitter);
    const double translation_mm =
        testing::TranslationDistance_mm(result.shaftToShaftBody, setup.shaftToShaftBody);
    const double translation = translation_mm / predicted.translation_mm;
    const double rotation =
        DegFromRad(testing::RotationDistance_rad(result.shaftToShaftBody, setup.shaftToShaftBody)) /
        predicted.rotation_deg;
    EXPECT_LT(translation, 3.5) << "seed " << seed;
    EXPECT_LT(rotation, 3.5) << "seed " << seed;
    sumTranslation += translation * translation;
    sumRotation += rotation * rotation;
    sum_mm2 += translation_mm * translation_mm;
    predicted_mm2 += predicted.translation_mm * predicted.translation_mm;
  }
  const ErrorRms rms{std::sqrt(sumTranslation / kSeeds), std::sqrt(sumRotation / kSeeds),
                     std::sqrt(sum_mm2 / kSeeds), std::sqrt(predicted_mm2 / kSeeds)};
  EXPECT_LT(rms.translation, 1.5) << DegFromRad(maxRotation_rad);
  EXPECT_LT(rms.rotation, 1.5) << DegFromRad(maxRotation_rad);
  return rms;
}

TEST(HandEyeCalibrationTest, NoisyStationsAreWithinTheNoiseBound) {
  for (double maxRotation_rad : {RadFromDeg(60.0), kPi}) {
    for (TransmitterModel model : {TransmitterModel::kMoving, TransmitterModel::kStatic}) {
      ExpectWithinTheNoiseBound(maxRotation_rad, model);
    }
  }
}

TEST(HandEyeCalibrationTest, StaticModelBeatsTheMovingModelOnAStillTransmitter) {
  // Same stations, both models. The predictions (PredictRms) of the two differ by the EmBody
  // terms of the loop variance; the static model must gain at least half the predicted gain in
  // RMS translation error, and never lose.
  for (double maxRotation_rad : {RadFromDeg(60.0), kPi}) {
    const ErrorRms moving = ExpectWithinTheNoiseBound(maxRotation_rad, TransmitterModel::kMoving);
    const ErrorRms still = ExpectWithinTheNoiseBound(maxRotation_rad, TransmitterModel::kStatic);
    std::cout << DegFromRad(maxRotation_rad) << "°: X translation RMS moving "
              << moving.translation_mm << " mm, static " << still.translation_mm << " mm, ratio "
              << still.translation_mm / moving.translation_mm << ", predicted "
              << still.predicted_mm / moving.predicted_mm << "\n";
    const double predictedGain = 1.0 - still.predicted_mm / moving.predicted_mm;
    EXPECT_LE(still.translation_mm, (1.0 - 0.5 * predictedGain) * moving.translation_mm);
  }
}

TEST(HandEyeCalibrationTest, ResidualsMatchTheStatedNoise) {
  // 12 of a calibration's 6 · 20 degrees of freedom go into X and Y, so the expected squared
  // residual RMS is 108/120 of the loop's variance. One calibration estimates an RMS to ±9%
  // (1σ, 60 samples per part); 30 of them to ±1.7%, so ±8% is about five standard errors.
  constexpr int kSeeds = 30;
  double residual_mm2 = 0.0, residual_deg2 = 0.0, predicted_mm2 = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 20, kPi, false);
    const HandEyeResult result = CalibrateHandEye(stations);
    residual_mm2 += result.residualRms_mm * result.residualRms_mm / kSeeds;
    residual_deg2 += result.residualRms_deg * result.residualRms_deg / kSeeds;
    for (const HandEyeStation& s : stations) {
      predicted_mm2 += LoopTranslationVariance_mm2(setup, s) / stations.size() / kSeeds;
    }
  }
  const double dofFactor = std::sqrt(108.0 / 120.0);
  EXPECT_NEAR(std::sqrt(residual_mm2) / (dofFactor * std::sqrt(predicted_mm2)), 1.0, 0.08);
  EXPECT_NEAR(std::sqrt(residual_deg2) / (dofFactor * std::sqrt(kLoopRotationVariance_deg2)), 1.0,
              0.08);
}

TEST(HandEyeCalibrationTest, ThresholdIsTheLargestStationDistrust) {
  Random random(53);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 20, RadFromDeg(60.0), false);
  for (double weight_mmPerDeg : {kDefaultRotationWeight_mmPerDeg, 1.0}) {
    HandEyeOptions options;
    options.rotationWeight_mmPerDeg = weight_mmPerDeg;
    const HandEyeResult result = CalibrateHandEye(stations, options);
    ASSERT_EQ(result.stationResiduals.size(), stations.size());
    double largest = 0.0, sum_mm2 = 0.0, sum_deg2 = 0.0;
    for (std::size_t i = 0; i < stations.size(); ++i) {
      const Distrust expected =
          DistrustOfLoop(DistrustLoop(result.shaftToShaftBody, result.emTrackerToEmBody,
                                      stations[i].shaftBodyToTracker, stations[i].emBodyToTracker,
                                      stations[i].shaftToEmTracker),
                         weight_mmPerDeg);
      EXPECT_NEAR(result.stationResiduals[i].value, expected.value, 1e-9);
      largest = std::max(largest, expected.value);
      sum_mm2 += expected.translation_mm * expected.translation_mm;
      sum_deg2 += expected.rotation_deg * expected.rotation_deg;
    }
    EXPECT_NEAR(result.distrustThreshold, largest, 1e-9);
    EXPECT_NEAR(result.residualRms_mm, std::sqrt(sum_mm2 / stations.size()), 1e-9);
    EXPECT_NEAR(result.residualRms_deg, std::sqrt(sum_deg2 / stations.size()), 1e-9);
  }
}

TEST(HandEyeCalibrationTest, StationOrderDoesNotMatter) {
  Random random(54);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 20, kPi, false);
  auto shuffled = stations;
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  const HandEyeResult a = CalibrateHandEye(stations), b = CalibrateHandEye(shuffled);
  EXPECT_TRUE(PosesNear(a.shaftToShaftBody, b.shaftToShaftBody, 1e-7, 1e-9));
  EXPECT_TRUE(PosesNear(a.emTrackerToEmBody, b.emTrackerToEmBody, 1e-7, 1e-9));
  EXPECT_NEAR(a.distrustThreshold, b.distrustThreshold, 1e-6);
}

TEST(HandEyeCalibrationTest, ReportsWhatItUsed) {
  Random random(55);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const HandEyeResult result = CalibrateHandEye(setup.Stations(random, 20, kPi, false));
  EXPECT_EQ(result.stationsUsed, 20);
  const AxEqualsXbSolution& motions = result.closedForm.axEqualsXb;
  EXPECT_EQ(
      motions.motionsUsed + motions.motionsDroppedNearZero + motions.motionsDroppedNearHalfTurn,
      190);
  EXPECT_GT(motions.axisSpread_deg, 30.0);
  EXPECT_LE(result.refinement.finalCost, result.refinement.initialCost);
}

std::string ErrorOf(const std::vector<HandEyeStation>& stations) {
  try {
    CalibrateHandEye(stations);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(HandEyeCalibrationTest, TwoStationsAreAnError) {
  Random random(56);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  EXPECT_EQ(ErrorOf(setup.Stations(random, 2, kPi, false)),
            "hand-eye calibration: stations: expected at least 3 with distinct rotation axes, "
            "got 2");
}

TEST(HandEyeCalibrationTest, RotationsAboutOneAxisAreAnError) {
  Random random(57);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  EXPECT_THAT(ErrorOf(testing::StationsAboutOneAxis(random, setup, 20, false)),
              HasSubstr("hand-eye calibration: motion axes: expected rotation axes spread by"));
}

TEST(HandEyeCalibrationTest, NaNPoseIsAnErrorNamingTheStation) {
  Random random(58);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  auto stations = setup.Stations(random, 10, kPi, false);
  stations[3].shaftToEmTracker.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ErrorOf(stations),
            "hand-eye station 4 of 10: shaftToEmTracker: expected a rigid transform, got a "
            "matrix whose matrix contains NaN or Inf");
}

TEST(HandEyeCalibrationTest, NonRigidPoseIsAnErrorNamingTheStation) {
  Random random(59);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  auto stations = setup.Stations(random, 10, kPi, false);
  stations[0].emBodyToTracker.linear() *= 1.01;
  EXPECT_THAT(ErrorOf(stations), HasSubstr("hand-eye station 1 of 10: emBodyToTracker: expected "
                                           "a rigid transform"));
  EXPECT_THAT(ErrorOf(stations), HasSubstr("not orthonormal"));
}

TEST(HandEyeCalibrationTest, StationsThatNeverMoveAreAnError) {
  Random random(60);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const Rigid3 pose = setup.RandomShaftToEmTracker(random, kPi);
  std::vector<HandEyeStation> stations;
  for (int i = 0; i < 5; ++i) stations.push_back(setup.NoisyStation(random, pose));
  EXPECT_THAT(ErrorOf(stations), HasSubstr("hand-eye calibration: motions: expected at least 2 "
                                           "motions rotating between 2° and 175°, got 0"));
}

}  // namespace
}  // namespace emtrust
