#include <gtest/gtest.h>

#include "Core/Calibration/HandEyeLoopNoise.h"
#include "Core/Tracking/Distrust.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using testing::Random;
using testing::SyntheticSetup;

TEST(HandEyeLoopNoiseTest, ResidualIsZeroForTheTruthAndMatchesTheDistrustLoop) {
  Random random(31);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const Rigid3 truth = setup.RandomShaftToEmTracker(random, kPi);
  EXPECT_LT(LoopResidual(setup.TrueStation(truth), setup.shaftToShaftBody, setup.emTrackerToEmBody)
                .norm(),
            1e-10);
  const HandEyeStation noisy = setup.NoisyStation(random, truth);
  const Vector6d residual = LoopResidual(noisy, setup.shaftToShaftBody, setup.emTrackerToEmBody);
  const Distrust distrust = DistrustOfLoop(
      DistrustLoop(setup.shaftToShaftBody, setup.emTrackerToEmBody, noisy.shaftBodyToTracker,
                   noisy.emBodyToTracker, noisy.shaftToEmTracker));
  EXPECT_NEAR(residual.head<3>().norm(), distrust.translation_mm, 1e-12);
  EXPECT_NEAR(DegFromRad(residual.tail<3>().norm()), distrust.rotation_deg, 1e-9);
}

TEST(HandEyeLoopNoiseTest, CovarianceMatchesMonteCarlo) {
  // Whitened residuals of many noisy measurements of one station must have unit covariance.
  // With N = 20000 samples an entry of the sample covariance has a standard error of about
  // √(2/N) = 0.01 on the diagonal and 0.007 off it; 0.05 is five of those.
  Random random(32);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  for (int station = 0; station < 3; ++station) {
    const Rigid3 truth = setup.RandomShaftToEmTracker(random, kPi);
    const Matrix6d whitening = Whitening(LoopCovariance(
        setup.TrueStation(truth), setup.shaftToShaftBody, setup.emTrackerToEmBody, {}));
    constexpr int kSamples = 20000;
    Matrix6d sum = Matrix6d::Zero();
    for (int i = 0; i < kSamples; ++i) {
      const Vector6d r = whitening * LoopResidual(setup.NoisyStation(random, truth),
                                                  setup.shaftToShaftBody, setup.emTrackerToEmBody);
      sum += r * r.transpose();
    }
    const Matrix6d deviation = sum / kSamples - Matrix6d::Identity();
    EXPECT_LT(deviation.cwiseAbs().maxCoeff(), 0.05) << deviation;
  }
}

TEST(HandEyeLoopNoiseTest, LeverArmsMatterAndNoiselessBodiesDrop) {
  Random random(33);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const HandEyeStation station = setup.TrueStation(setup.RandomShaftToEmTracker(random, kPi));
  StationNoise emOnly;
  emOnly.shaftBody = {0.0, 0.0};
  emOnly.emBody = {0.0, 0.0};
  const Matrix6d em =
      LoopCovariance(station, setup.shaftToShaftBody, setup.emTrackerToEmBody, emOnly);
  const double positionVariance = 1.4 * 1.4 / 3.0;
  const double rotationVariance = RadFromDeg(0.5) * RadFromDeg(0.5) / 3.0;
  Matrix6d expected = Matrix6d::Zero();
  expected.diagonal() << Eigen::Vector3d::Constant(positionVariance),
      Eigen::Vector3d::Constant(rotationVariance);
  EXPECT_LT((em - expected).norm(), 1e-15);
  const Matrix6d all = LoopCovariance(station, setup.shaftToShaftBody, setup.emTrackerToEmBody, {});
  // The optical bodies add 2 · 0.4²/3 mm² per axis and more through their lever arms.
  const double added_mm2 = all.topLeftCorner<3, 3>().trace() - em.topLeftCorner<3, 3>().trace();
  EXPECT_GT(added_mm2, 2 * 0.4 * 0.4);
}

}  // namespace
}  // namespace emtrust
