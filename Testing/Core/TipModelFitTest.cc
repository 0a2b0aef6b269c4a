// The nearest reachable tip pose (TipModelFit) and the tip estimator built on it: noise-free
// the search returns the true bending to 1e-9 for a continuum section and for a hinge, from a
// cold and from a warm start; poses off the model keep their bending and show their error as
// the residual; and the estimator tells a distorted tip from a distorted shaft.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/TipEstimator.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;

TipModelFitSettings Settings(double length_mm) {
  testing::Random random(5);
  TipModelFitSettings settings;
  settings.model.bendBaseToShaft.linear() = testing::RandomRotationUpTo(random, RadFromDeg(20.0));
  settings.model.bendBaseToShaft.translation() = Eigen::Vector3d(5.85, 0.4, 10.0);
  settings.model.tipToBendEnd.linear() = testing::RandomRotationUpTo(random, RadFromDeg(30.0));
  settings.model.tipToBendEnd.translation() = Eigen::Vector3d(-5.85, 0.3, 8.0);
  settings.model.length_mm = length_mm;
  settings.minimum = {RadFromDeg(-70.0), RadFromDeg(-70.0)};
  settings.maximum = {RadFromDeg(70.0), RadFromDeg(70.0)};
  return settings;
}

Bending RandomBending(testing::Random& random) {
  std::uniform_real_distribution<double> uniform(RadFromDeg(-68.0), RadFromDeg(68.0));
  return {uniform(random), uniform(random)};
}

class TipModelFitTest : public ::testing::TestWithParam<double> {};

TEST_P(TipModelFitTest, NoiseFreeGivesTheTrueBendingFromColdAndWarmStarts) {
  const TipModelFitSettings settings = Settings(GetParam());
  testing::Random random(11);
  for (int i = 0; i < 50; ++i) {
    const Bending truth = RandomBending(random);
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    const Rigid3 tip = shaft * TipToShaftOf(settings.model, truth);
    // Cold, and warm from a previous sample up to 10° away in each parameter.
    std::uniform_real_distribution<double> step(RadFromDeg(-10.0), RadFromDeg(10.0));
    const Bending starts[] = {BendingFromRotation(settings, shaft, tip),
                              {truth.a_rad + step(random), truth.b_rad + step(random)}};
    for (const Bending& start : starts) {
      TipModelFit fit;
      FitTipModel(settings, shaft, tip, start, &fit);
      EXPECT_NEAR(fit.bending.a_rad, truth.a_rad, 1e-9);
      EXPECT_NEAR(fit.bending.b_rad, truth.b_rad, 1e-9);
      EXPECT_LT(fit.residual_mm, 1e-9);
      EXPECT_LT(fit.residual_deg, 1e-9);
      EXPECT_TRUE(PosesNear(fit.tipModelToTracker, tip, 1e-9, 1e-9));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ContinuumAndHinge, TipModelFitTest, ::testing::Values(30.0, 0.0));

TEST(TipModelFitTest, AnOffsetNoBendingExplainsIsTheResidual) {
  const TipModelFitSettings settings = Settings(30.0);
  testing::Random random(12);
  const Bending truth{RadFromDeg(25.0), RadFromDeg(-40.0)};
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 reachable = shaft * TipToShaftOf(settings.model, truth);
  // Along the bending's own rotation axis at the tip the arc cannot move: an offset there is
  // left whole, with the bending unchanged.
  const Eigen::Vector3d axis = (shaft * settings.model.bendBaseToShaft).linear() *
                               Eigen::Vector3d(-truth.b_rad, truth.a_rad, 0.0).normalized();
  Rigid3 measured = reachable;
  measured.translation() += 6.0 * axis;
  TipModelFit fit;
  FitTipModel(settings, shaft, measured, truth, &fit);
  EXPECT_GT(fit.residual_mm, 4.0);
  EXPECT_LT(fit.residual_mm, 6.0 + 1e-9);
  EXPECT_NEAR(fit.bending.a_rad, truth.a_rad, RadFromDeg(3.0));
  EXPECT_NEAR(fit.bending.b_rad, truth.b_rad, RadFromDeg(3.0));
}

TEST(TipModelFitTest, StaysInsideTheCalibratedRange) {
  TipModelFitSettings settings = Settings(30.0);
  settings.maximum.a_rad = RadFromDeg(20.0);
  testing::Random random(13);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings.model, {RadFromDeg(60.0), 0.0});
  TipModelFit fit;
  FitTipModel(settings, shaft, tip, {}, &fit);
  EXPECT_NEAR(fit.bending.a_rad, RadFromDeg(25.0), 1e-12);  // the range and its 5° margin
  EXPECT_GT(fit.residual_mm, 10.0);
}

// A sample whose optical chain and redundancy were computed, as DistrustMonitor leaves it.
SampleResult Sample(const Rigid3& shaftOptical, const Rigid3& shaftEm, const Rigid3& tipEm,
                    double time_s) {
  SampleResult sample;
  sample.time_s = time_s;
  sample.state = TrustState::kOk;
  sample.hasTip = true;
  sample.shaftCalibratedToTracker = shaftOptical;
  sample.shaftToTracker = shaftEm;
  sample.tipToTracker = tipEm;
  sample.tipRedundToTracker =
      CorrectTipByRedundancy(shaftOptical, shaftEm, tipEm, RedundancyMethod::kRigid);
  return sample;
}

TEST(TipEstimatorTest, TellsADistortedTipFromADistortedShaft) {
  TipEstimatorSettings settings;
  settings.fit = Settings(30.0);
  settings.threshold_mm = 3.0;
  TipEstimator estimator(settings);
  testing::Random random(14);
  const Bending bending{RadFromDeg(-30.0), RadFromDeg(15.0)};
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings.fit.model, bending);

  SampleResult clean = Sample(shaft, shaft, tip, 0.0);
  estimator.Update(&clean);
  EXPECT_EQ(clean.state, TrustState::kOk);
  EXPECT_LT(clean.tipDistrust_mm, 1e-9);
  EXPECT_TRUE(PosesNear(clean.tipFusedToTracker, tip, 1e-9, 1e-9));

  // Metal at the shaft only: δ would say DISTORTED; the tip is right and is kept.
  Rigid3 shaftWrong = shaft;
  shaftWrong.translation() += Eigen::Vector3d(8.0, -4.0, 3.0);
  SampleResult shaftDistorted = Sample(shaft, shaftWrong, tip, 0.02);
  estimator.Update(&shaftDistorted);
  EXPECT_EQ(shaftDistorted.state, TrustState::kOk);
  EXPECT_LT(shaftDistorted.tipDistrust_mm, 0.5);
  EXPECT_TRUE(PosesNear(shaftDistorted.tipFusedToTracker, tip, 0.5, RadFromDeg(0.5)));

  // Metal at the tip only: the tip's distrust sees it, and the fused tip is on the model.
  Rigid3 tipWrong = tip;
  tipWrong.translation() += Eigen::Vector3d(0.0, 7.0, -5.0);
  tipWrong.linear() =
      tipWrong.linear() * Eigen::AngleAxisd(RadFromDeg(4.0), Eigen::Vector3d::UnitX()).matrix();
  SampleResult tipDistorted = Sample(shaft, shaft, tipWrong, 0.04);
  estimator.Update(&tipDistorted);
  EXPECT_EQ(tipDistorted.state, TrustState::kCorrected);
  EXPECT_GT(tipDistorted.tipDistrust_mm, settings.threshold_mm);
  const double rawError_mm = (tipWrong.translation() - tip.translation()).norm();
  const double fusedError_mm =
      (tipDistorted.tipFusedToTracker.translation() - tip.translation()).norm();
  EXPECT_LT(fusedError_mm, 0.5 * rawError_mm);

  // The vision-corrected tip, where a frame gives it, pulls the fused tip to the truth.
  SampleResult withVision = Sample(shaft, shaft, tipWrong, 0.06);
  estimator.Update(&withVision, &tip);
  EXPECT_LT((withVision.tipFusedToTracker.translation() - tip.translation()).norm(), fusedError_mm);
}

TEST(TipEstimatorTest, LeavesUnknownSamplesAlone) {
  TipEstimatorSettings settings;
  settings.fit = Settings(30.0);
  TipEstimator estimator(settings);
  SampleResult sample;
  sample.hasTip = true;
  sample.state = TrustState::kUnknown;
  estimator.Update(&sample);
  EXPECT_FALSE(sample.hasModel);
  EXPECT_EQ(sample.state, TrustState::kUnknown);
}

TEST(TipEstimatorTest, ParsesDistrustSources) {
  DistrustSource source = DistrustSource::kShaft;
  EXPECT_TRUE(ParseDistrustSource("Tip", &source));
  EXPECT_EQ(source, DistrustSource::kTip);
  EXPECT_STREQ(ToString(source), "Tip");
  EXPECT_FALSE(ParseDistrustSource("tip", &source));
}

}  // namespace
}  // namespace emtrust
