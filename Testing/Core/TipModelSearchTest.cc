// The global search over the calibrated range (TipModelSearch): whatever the start — none,
// every start over the range, the previous sample's of a distant bending, the other sense of a
// bending — noise-free data comes back to 1e-9 for a continuum section and for a hinge; a tip
// turned right round is far from the model, not near; and on noisy, distorted and off-model
// data the fit it reports is never worse than the true bending (its χ² is never above the χ²
// there), the property whose failure showed a tip 20 mm off as CORRECTED (issue 21).
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/TipModelFit.h"
#include "Support/PoseMatchers.h"
#include "Support/TipModels.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;

class TipModelSearchTest : public ::testing::TestWithParam<double> {
 protected:
  TipModelFitSettings settings_ = testing::SampleTipModel(GetParam());
  TipModelSearch search_{settings_};
};

void ExpectTrueBending(const TipModelFit& fit, const Bending& truth, const Rigid3& tip) {
  EXPECT_NEAR(fit.bending.a_rad, truth.a_rad, 1e-9);
  EXPECT_NEAR(fit.bending.b_rad, truth.b_rad, 1e-9);
  EXPECT_LT(fit.residual_mm, 1e-9);
  EXPECT_LT(fit.residual_deg, 1e-9);
  EXPECT_TRUE(PosesNear(fit.tipModelToTracker, tip, 1e-9, 1e-9));
}

TEST_P(TipModelSearchTest, EverySampleColdGivesTheTrueBending) {
  Random random(21);
  for (int i = 0; i < 200; ++i) {
    const Bending truth = testing::RandomBending(random);
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    const Rigid3 tip = shaft * TipToShaftOf(settings_.model, truth);
    TipModelFit fit;
    search_.Fit(shaft, tip, nullptr, &fit);
    ExpectTrueBending(fit, truth, tip);
  }
}

TEST_P(TipModelSearchTest, EveryStartOverTheRangeGivesTheTrueBending) {
  Random random(22);
  const Bending truth{RadFromDeg(-55.0), RadFromDeg(42.0)};
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Rigid3 tip = shaft * TipToShaftOf(settings_.model, truth);
  for (double a_deg = -75.0; a_deg <= 75.0; a_deg += 5.0) {
    for (double b_deg = -75.0; b_deg <= 75.0; b_deg += 5.0) {
      const Bending start{RadFromDeg(a_deg), RadFromDeg(b_deg)};
      TipModelFit fit;
      search_.Fit(shaft, tip, &start, &fit);
      ExpectTrueBending(fit, truth, tip);
    }
  }
}

TEST_P(TipModelSearchTest, FindsEitherSenseOfABendingFromTheOther) {
  Random random(23);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  for (const Bending& truth : {Bending{RadFromDeg(60.0), RadFromDeg(10.0)},
                               Bending{RadFromDeg(-10.0), RadFromDeg(-65.0)}}) {
    const Bending other{-truth.a_rad, -truth.b_rad};
    for (const auto& [actual, start] : {std::pair{truth, other}, std::pair{other, truth}}) {
      const Rigid3 tip = shaft * TipToShaftOf(settings_.model, actual);
      TipModelFit fit;
      search_.Fit(shaft, tip, &start, &fit);
      ExpectTrueBending(fit, actual, tip);
    }
  }
}

TEST_P(TipModelSearchTest, ATipTurnedRightRoundIsFarFromTheModelNotNear) {
  Random random(24);
  const Rigid3 shaft = testing::RandomPose(random, 300.0);
  const Bending truth{RadFromDeg(20.0), RadFromDeg(-30.0)};
  Rigid3 tip = shaft * TipToShaftOf(settings_.model, truth);
  // Turned 175° about its own z: the sine of the angle (0.09) would call it 5° off.
  tip.linear() =
      tip.linear() * Eigen::AngleAxisd(RadFromDeg(175.0), Eigen::Vector3d::UnitZ()).matrix();
  TipModelFit fit;
  search_.Fit(shaft, tip, &truth, &fit);
  EXPECT_GT(fit.residual_deg, 90.0);
  EXPECT_GT(fit.rotationChiSquare, 1e4);
}

// Distortion of every kind a real field gives, and then some: offsets up to 20 mm, turns up to
// 20°, one in ten turned by 150–180°; starts unrelated to the sample.
TEST_P(TipModelSearchTest, TheReportedFitIsNeverWorseThanTheTrueBending) {
  Random random(25);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Bending truth = testing::RandomBending(random);
    const Rigid3 shaft = testing::RandomPose(random, 300.0);
    Rigid3 tip = shaft * TipToShaftOf(settings_.model, truth) *
                 testing::RandomNoise(random, 20.0 * unit(random), RadFromDeg(20.0) * unit(random));
    if (unit(random) < 0.1) {
      tip.linear() = tip.linear() * Eigen::AngleAxisd(RadFromDeg(150.0 + 30.0 * unit(random)),
                                                      testing::RandomUnitVector(random))
                                        .matrix();
    }
    const Bending start = testing::RandomBending(random);
    TipModelFit fit;
    search_.Fit(shaft, tip, &start, &fit);
    const double atTruth = testing::ChiSquareAt(settings_, shaft, tip, truth);
    EXPECT_LE(fit.chiSquare, atTruth * (1.0 + 1e-9) + 1e-9) << "sample " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(ContinuumAndHinge, TipModelSearchTest, ::testing::Values(30.0, 0.0));

TEST(TipModelSearch, SpansTheCalibratedRangeWithItsMarginInStepsOfAtMostTenDegrees) {
  TipModelFitSettings settings = testing::SampleTipModel(30.0);
  settings.minimum = {RadFromDeg(-40.0), RadFromDeg(-60.0)};
  settings.maximum = {RadFromDeg(40.0), RadFromDeg(60.0)};
  const TipModelSearch search(settings);
  // 130° with the margins: 14 nodes, 10° apart.
  EXPECT_EQ(search.nodesPerAxis(), 14);
}

}  // namespace
}  // namespace emtrust
