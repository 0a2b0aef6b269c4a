// The nearest reachable tip pose's local search (FitTipModel): noise-free it returns the true
// bending to 1e-9 for a continuum section and for a hinge, from a start by the rotation and from
// a warm start; poses off the model keep their bending and show their error as the residual;
// the search stays inside the calibrated range.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/TipModelFit.h"
#include "Support/PoseMatchers.h"
#include "Support/TipModels.h"

namespace emtrust {
namespace {

using testing::PosesNear;

TipModelFitSettings Settings(double length_mm) { return testing::SampleTipModel(length_mm); }

Bending RandomBending(testing::Random& random) { return testing::RandomBending(random); }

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

}  // namespace
}  // namespace emtrust
