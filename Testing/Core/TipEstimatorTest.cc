// The tip estimator (TipEstimator): every estimate of the tip brought to the model by the global
// search, those the stated noise cannot explain left out, the rest fused; the fused tip's σ; the
// states it sets and the reasons it gives. Tested on data its model did not generate too: a
// continuum read by a hinge model and the reverse, the noise calibrated as `calibrate bending`
// calibrates it — a correction shown must be one that can be trusted (issue 21).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "Core/Tracking/TipEstimator.h"
#include "Support/PoseMatchers.h"
#include "Support/TipModels.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;
using testing::TipSample;

TipEstimatorSettings Settings(double length_mm = 30.0) {
  TipEstimatorSettings settings;
  settings.fit = testing::SampleTipModel(length_mm);
  settings.threshold_mm = 3.0;
  return settings;
}

Rigid3 Turned(const Rigid3& pose, double angle_deg, const Eigen::Vector3d& axis) {
  Rigid3 turned = pose;
  turned.linear() = pose.linear() * Eigen::AngleAxisd(RadFromDeg(angle_deg), axis).matrix();
  return turned;
}

TEST(TipEstimatorTest, KeepsAGoodTipUnderAShaftInError) {
  const TipEstimatorSettings settings = Settings();
  TipEstimator estimator(settings);
  Random random(14);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip =
      shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(-30.0), RadFromDeg(15.0)});

  SampleResult clean = TipSample(shaft, shaft, tip, 0.0);
  estimator.Update(&clean);
  EXPECT_EQ(clean.state, TrustState::kOk);
  EXPECT_TRUE(clean.tipFitsModel);
  ASSERT_TRUE(clean.hasFused);
  EXPECT_LT(clean.tipDistrust_mm, 1e-9);
  EXPECT_TRUE(PosesNear(clean.tipFusedToTracker, tip, 1e-9, 1e-9));
  EXPECT_GT(clean.tipFusedSigma_mm, 0.0);
  EXPECT_LT(clean.tipFusedSigma_mm, 1.0);

  // Metal at the shaft only: δ would say DISTORTED; the tip is right and is kept.
  Rigid3 shaftWrong = shaft;
  shaftWrong.translation() += Eigen::Vector3d(8.0, -4.0, 3.0);
  SampleResult shaftDistorted = TipSample(shaft, shaftWrong, tip, 0.02);
  estimator.Update(&shaftDistorted);
  EXPECT_EQ(shaftDistorted.state, TrustState::kOk);
  EXPECT_TRUE(PosesNear(shaftDistorted.tipFusedToTracker, tip, 0.05, RadFromDeg(0.05)))
      << "the redundancy correction, 10 mm and so uncertain, has next to no say";
}

TEST(TipEstimatorTest, ATipNoBendingCanReachIsDistortedWithNoFusedTip) {
  const TipEstimatorSettings settings = Settings();
  TipEstimator estimator(settings);
  Random random(15);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip =
      shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(20.0), RadFromDeg(-30.0)});
  // The shaft sensor is right, so the redundancy correction leaves the tip as it is: nothing
  // vouches for any bending.
  for (const Rigid3& wrong : {Turned(tip, 171.0, Eigen::Vector3d::UnitX()),
                              Rigid3(Eigen::Translation3d(0.0, 12.0, -9.0) * tip)}) {
    SampleResult sample = TipSample(shaft, shaft, wrong, 0.0);
    estimator.Update(&sample);
    EXPECT_EQ(sample.state, TrustState::kDistorted);
    EXPECT_FALSE(sample.tipFitsModel);
    EXPECT_FALSE(sample.hasFused);
    EXPECT_EQ(sample.tipDistrust_mm, sample.modelResidual_mm) << "from its own nearest pose";
    EXPECT_TRUE(std::isnan(sample.tipFusedSigma_mm));
    EXPECT_NE(std::string(sample.reason).find("the bending model does not fit this sample"),
              std::string::npos)
        << sample.reason;
  }
}

TEST(TipEstimatorTest, AFieldErrorSharedByBothSensorsIsCorrectedByTheRedundancyEstimate) {
  const TipEstimatorSettings settings = Settings();
  TipEstimator estimator(settings);
  Random random(16);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(40.0), RadFromDeg(5.0)});
  // The whole EM frame off by 9 mm and 5°: the raw tip does not fit, its correction does.
  Rigid3 error = Rigid3::Identity();
  error.linear() =
      Eigen::AngleAxisd(RadFromDeg(5.0), Eigen::Vector3d(1, 2, 0).normalized()).matrix();
  error.translation() = Eigen::Vector3d(6.0, -5.0, 4.0);
  SampleResult sample = TipSample(shaft, error * shaft, error * tip, 0.0);
  estimator.Update(&sample);
  EXPECT_FALSE(sample.tipFitsModel);
  ASSERT_TRUE(sample.hasFused);
  EXPECT_EQ(sample.state, TrustState::kCorrected);
  EXPECT_TRUE(PosesNear(sample.tipFusedToTracker, tip, 1e-6, 1e-6));
  EXPECT_GT(sample.tipDistrust_mm, settings.threshold_mm);
}

TEST(TipEstimatorTest, TheVisionTipCorrectsWhereItFitsAndIsLeftOutWhereItDoesNot) {
  const TipEstimatorSettings settings = Settings();
  Random random(17);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip =
      shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(-50.0), RadFromDeg(25.0)});
  const Rigid3 wrong =
      Rigid3(Eigen::Translation3d(7.0, 0.0, -5.0)) * Turned(tip, 4.0, Eigen::Vector3d::UnitX());

  TipEstimator estimator(settings);
  SampleResult withVision = TipSample(shaft, shaft, wrong, 0.0);
  estimator.Update(&withVision, &tip);
  EXPECT_EQ(withVision.state, TrustState::kCorrected);
  EXPECT_TRUE(PosesNear(withVision.tipFusedToTracker, tip, 1e-6, 1e-6));

  // A good raw tip with a vision tip 25 mm off: the fusion is the raw tip's own, to the bit.
  const Rigid3 visionWrong = Rigid3(Eigen::Translation3d(0.0, 25.0, 0.0)) * tip;
  TipEstimator alone(settings), both(settings);
  SampleResult rawOnly = TipSample(shaft, shaft, tip, 0.0);
  SampleResult withBadVision = TipSample(shaft, shaft, tip, 0.0);
  alone.Update(&rawOnly);
  both.Update(&withBadVision, &visionWrong);
  EXPECT_EQ(withBadVision.state, TrustState::kOk);
  EXPECT_TRUE(PosesNear(withBadVision.tipFusedToTracker, rawOnly.tipFusedToTracker, 1e-12, 1e-12));
  EXPECT_EQ(withBadVision.tipFusedSigma_mm, rawOnly.tipFusedSigma_mm);
}

TEST(TipEstimatorTest, EstimatesThatEachFitButDisagreeAreNotAveraged) {
  const TipEstimatorSettings settings = Settings();
  Random random(18);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Bending truth{RadFromDeg(10.0), RadFromDeg(30.0)};
  const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, truth);
  // The vision tip is a reachable pose, 25° of bending away: on its own it fits the model.
  const Rigid3 vision =
      shaft * TipToShaftOf(settings.fit.model, {truth.a_rad + RadFromDeg(25.0), truth.b_rad});
  TipEstimator estimator(settings);
  SampleResult sample = TipSample(shaft, shaft, tip, 0.0);
  estimator.Update(&sample, &vision);
  ASSERT_TRUE(sample.hasFused);
  EXPECT_TRUE(PosesNear(sample.tipFusedToTracker, tip, 1e-6, 1e-6))
      << "the raw and redundancy estimates agree and outweigh the one that disagrees";
}

TEST(TipEstimatorTest, ATipBentBeyondTheCalibratedRangeIsUnknown) {
  TipEstimatorSettings settings = Settings();
  settings.fit.maximum.a_rad = RadFromDeg(30.0);
  TipEstimator estimator(settings);
  Random random(19);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(65.0), 0.0});
  SampleResult sample = TipSample(shaft, shaft, tip, 0.0);
  estimator.Update(&sample);
  EXPECT_EQ(sample.state, TrustState::kUnknown);
  EXPECT_NE(std::string(sample.reason).find("beyond the calibrated range"), std::string::npos)
      << sample.reason;
}

TEST(TipEstimatorTest, AnUncertainFusedTipIsNoCorrection) {
  TipEstimatorSettings settings = Settings();
  settings.maxFusedSigma_mm = 0.01;
  TipEstimator estimator(settings);
  Random random(20);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, {RadFromDeg(40.0), RadFromDeg(5.0)});
  Rigid3 error = Rigid3::Identity();
  error.translation() = Eigen::Vector3d(6.0, -5.0, 4.0);
  SampleResult sample = TipSample(shaft, error * shaft, error * tip, 0.0);
  estimator.Update(&sample);
  EXPECT_FALSE(sample.hasFused) << "no estimate to show";
  EXPECT_TRUE(std::isnan(sample.tipFusedSigma_mm));
  EXPECT_EQ(sample.state, TrustState::kDistorted);
  EXPECT_NE(std::string(sample.reason).find("uncertain"), std::string::npos) << sample.reason;
}

TEST(TipEstimatorTest, LeavesUnknownSamplesAlone) {
  TipEstimator estimator(Settings());
  SampleResult sample;
  sample.hasTip = true;
  sample.state = TrustState::kUnknown;
  estimator.Update(&sample);
  EXPECT_FALSE(sample.hasModel);
  EXPECT_FALSE(sample.hasFused);
  EXPECT_EQ(sample.state, TrustState::kUnknown);
}

// Consecutive samples far apart in bending, 25 ms apart (warm starts from the other one), and
// after gaps shorter and longer than the warm start's limit: each comes back to 1e-9.
TEST(TipEstimatorTest, AlternatingDistantBendingsAndGapsGiveEachTrueTip) {
  for (const double length_mm : {30.0, 0.0}) {
    const TipEstimatorSettings settings = Settings(length_mm);
    TipEstimator estimator(settings);
    Random random(26);
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    const Bending bendings[] = {{RadFromDeg(-60.0), RadFromDeg(50.0)},
                                {RadFromDeg(55.0), RadFromDeg(-45.0)}};
    const double steps_s[] = {0.025, 0.025, 0.3, 2.0, 0.025, 0.6, 0.025, 0.025};
    double time_s = 0.0;
    for (int i = 0; i < 8; ++i) {
      time_s += steps_s[i];
      const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, bendings[i % 2]);
      SampleResult sample = TipSample(shaft, shaft, tip, time_s);
      estimator.Update(&sample);
      ASSERT_TRUE(sample.hasFused);
      EXPECT_TRUE(PosesNear(sample.tipFusedToTracker, tip, 1e-9, 1e-9)) << length_mm << " " << i;
      EXPECT_EQ(sample.state, TrustState::kOk);
    }
  }
}

// On the model's own noise (per axis, a third of the stated square) and the optical shaft's
// (0.4 mm, 0.12°: about the 0.5 mm at the tip the σ allows for), the fused tip's σ is honest:
// within three of it on 99 % of samples, and near the RMS error.
TEST(TipEstimatorTest, TheFusedSigmaHoldsOnTheStatedNoise) {
  const TipEstimatorSettings settings = Settings();
  TipEstimator estimator(settings);
  Random random(27);
  int within = 0, fitting = 0;
  double sumError2 = 0.0, sumSigma2 = 0.0;
  constexpr int kSamples = 2000;
  for (int i = 0; i < kSamples; ++i) {
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    const Rigid3 tip =
        shaft * TipToShaftOf(settings.fit.model, testing::RandomBending(random, 60.0));
    const Rigid3 measured = tip * testing::RandomNoise(random, settings.fit.noise_mm,
                                                       RadFromDeg(settings.fit.noise_deg));
    const Rigid3 shaftEm = shaft * testing::RandomNoise(random, 1.4, RadFromDeg(0.5));
    const Rigid3 shaftOptical = shaft * testing::RandomNoise(random, 0.4, RadFromDeg(0.12));
    SampleResult sample = TipSample(shaftOptical, shaftEm, measured, 0.5 * i);
    estimator.Update(&sample);
    fitting += sample.tipFitsModel;
    ASSERT_TRUE(sample.hasFused);
    const double error = (sample.tipFusedToTracker.translation() - tip.translation()).norm();
    within += error <= 3.0 * sample.tipFusedSigma_mm;
    sumError2 += error * error;
    sumSigma2 += sample.tipFusedSigma_mm * sample.tipFusedSigma_mm;
  }
  EXPECT_GE(fitting, int(0.995 * kSamples)) << "rejection rate 1e-3 per test";
  EXPECT_GE(within, int(0.99 * kSamples));
  EXPECT_NEAR(std::sqrt(sumError2 / sumSigma2), 1.0, 0.35);
}

// The transducer is never exactly the model: a 20 mm continuum read by a hinge at its middle,
// and a hinge read by a 15 mm continuum about it (the pseudo-rigid-body pair, a few mm apart at
// large bendings). The noise and the model's error are calibrated as `calibrate bending` does on
// a clean sweep: the noise from the raw tip's residual (RMS × √(6/4)), the model's error from
// what of that residual the sensor's stated noise (1.4 mm) does not explain. Then on noisy
// samples, half of them with the field's error: the clean ones fit, and wherever a sample is
// CORRECTED its fused tip is within 3 σ of the truth (99 %) and never worse than raw by more
// than 3 mm. A 30 mm continuum is too far from a hinge (2.6 mm at the tip): nothing is CORRECTED.
struct OffModelCase {
  bool continuumTruth;
  double length_mm;
  bool corrects;
};
class OffModelTest : public ::testing::TestWithParam<OffModelCase> {};

TEST_P(OffModelTest, NeverConfidentlyWrong) {
  const bool continuumTruth = GetParam().continuumTruth;
  const double length_mm = GetParam().length_mm;
  const TipModelFitSettings continuum = testing::SampleTipModel(length_mm);
  TipModelFitSettings hinge = continuum;
  hinge.model.length_mm = 0.0;
  hinge.model.bendBaseToShaft =
      continuum.model.bendBaseToShaft * Eigen::Translation3d(0, 0, 0.5 * length_mm);
  hinge.model.tipToBendEnd =
      Eigen::Translation3d(0, 0, 0.5 * length_mm) * continuum.model.tipToBendEnd;
  const BendingModel& truthModel = continuumTruth ? continuum.model : hinge.model;
  TipEstimatorSettings settings;
  settings.fit = continuumTruth ? hinge : continuum;
  settings.threshold_mm = 4.0;
  Random random(28);
  auto noisyTip = [&](const Rigid3& shaft, const Bending& bending) {
    return shaft * TipToShaftOf(truthModel, bending) *
           testing::RandomNoise(random, 1.4, RadFromDeg(0.5));
  };
  double position2 = 0.0, rotation2 = 0.0;
  const TipModelSearch sweepSearch(settings.fit);
  constexpr int kSweep = 1000;
  for (int i = 0; i < kSweep; ++i) {
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    TipModelFit fit;
    sweepSearch.Fit(shaft, noisyTip(shaft, testing::RandomBending(random, 65.0)), nullptr, &fit);
    position2 += fit.residual_mm * fit.residual_mm;
    rotation2 += fit.residual_deg * fit.residual_deg;
  }
  settings.fit.noise_mm = std::sqrt(1.5 * position2 / kSweep);
  settings.fit.noise_deg = std::sqrt(1.5 * rotation2 / kSweep);
  settings.modelError_mm = std::sqrt(std::max(0.0, position2 / kSweep - 1.4 * 1.4 * 4.0 / 6.0));

  TipEstimator estimator(settings);
  int clean = 0, cleanFitting = 0, corrected = 0, within = 0;
  for (int i = 0; i < 2000; ++i) {
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    const Bending bending = testing::RandomBending(random, 60.0);
    const Rigid3 tip = shaft * TipToShaftOf(truthModel, bending);
    const bool distorted = i % 2 == 1;
    // The field's error, shared by both sensors, with a part the tip sees on its own.
    const Rigid3 fieldError =
        distorted ? testing::RandomNoise(random, 10.0, RadFromDeg(4.0)) : Rigid3::Identity();
    const Rigid3 ownError =
        distorted ? testing::RandomNoise(random, 4.0, RadFromDeg(2.0)) : Rigid3::Identity();
    const Rigid3 shaftEm = fieldError * shaft * testing::RandomNoise(random, 1.4, RadFromDeg(0.5));
    const Rigid3 tipEm = ownError * fieldError * noisyTip(shaft, bending);
    SampleResult sample = TipSample(shaft, shaftEm, tipEm, 0.025 * i);
    estimator.Update(&sample);
    if (!distorted) {
      ++clean;
      cleanFitting += sample.tipFitsModel;
    }
    const double raw = (tipEm.translation() - tip.translation()).norm();
    if (sample.state != TrustState::kCorrected) continue;
    ++corrected;
    const double fused = (sample.tipFusedToTracker.translation() - tip.translation()).norm();
    within += fused <= 3.0 * sample.tipFusedSigma_mm;
    EXPECT_LE(fused, raw + 3.0) << "sample " << i;
  }
  EXPECT_GE(cleanFitting, int(0.97 * clean));
  if (!GetParam().corrects) {
    EXPECT_GT(settings.modelError_mm, settings.maxFusedSigma_mm);
    EXPECT_EQ(corrected, 0);
    return;
  }
  EXPECT_GT(corrected, 100);
  EXPECT_GE(within, int(0.99 * corrected));
}

INSTANTIATE_TEST_SUITE_P(ContinuumByHingeAndHingeByContinuum, OffModelTest,
                         ::testing::Values(OffModelCase{true, 20.0, true},
                                           OffModelCase{false, 15.0, true},
                                           OffModelCase{true, 30.0, false}));

TEST(TipEstimatorTest, ParsesDistrustSources) {
  DistrustSource source = DistrustSource::kShaft;
  EXPECT_TRUE(ParseDistrustSource("Tip", &source));
  EXPECT_EQ(source, DistrustSource::kTip);
  EXPECT_STREQ(ToString(source), "Tip");
  EXPECT_FALSE(ParseDistrustSource("tip", &source));
}

}  // namespace
}  // namespace emtrust
