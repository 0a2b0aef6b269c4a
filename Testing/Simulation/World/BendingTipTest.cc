#include <gtest/gtest.h>

#include <cmath>

#include "Simulation/World/BendingTip.h"
#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {
namespace {

TEST(BendingTipTest, StraightTipIsTheConfiguredTipToShaft) {
  const TransducerGeometry transducer = DefaultWorldConfig().transducer;
  Rigid3 straight = transducer.shaftToBendBase.inverse();
  straight.translate(Eigen::Vector3d(0, 0, transducer.bendLength_mm));
  straight = straight * transducer.tipToBendEnd;
  EXPECT_LT((TipToShaft(transducer, Steering{}).matrix() - straight.matrix()).norm(), 1e-12);
}

TEST(BendingTipTest, QuarterArcsEndWhereTheCircleSays) {
  const double length_mm = 30.0;
  const double radius_mm = length_mm / (kPi / 2.0);
  const Rigid3 up = BendEndToBendBase(Steering{kPi / 2.0, 0.0}, length_mm);
  EXPECT_LT((up.translation() - Eigen::Vector3d(radius_mm, 0, radius_mm)).norm(), 1e-9);
  EXPECT_LT((up.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  const Rigid3 down = BendEndToBendBase(Steering{-kPi / 2.0, 0.0}, length_mm);
  EXPECT_LT((down.translation() - Eigen::Vector3d(-radius_mm, 0, radius_mm)).norm(), 1e-9);
  const Rigid3 side = BendEndToBendBase(Steering{0.0, kPi / 2.0}, length_mm);
  EXPECT_LT((side.translation() - Eigen::Vector3d(0, radius_mm, radius_mm)).norm(), 1e-9);
  EXPECT_LT((side.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(BendingTipTest, ThePoseIsContinuousThroughStraightAndTheSeriesSwitch) {
  const double length_mm = 30.0;
  for (double a : {-1e-7, -1e-5, 1e-5, 1e-7}) {
    // To first order the end moves sideways by L θ / 2 and stays L along the axis.
    const Rigid3 end = BendEndToBendBase(Steering{a, 0.5 * a}, length_mm);
    const double theta = std::hypot(a, 0.5 * a);
    EXPECT_NEAR(end.translation().head<2>().norm(), length_mm * theta / 2.0, 1e-12);
    EXPECT_NEAR(end.translation().z(), length_mm, 1e-9);
  }
  // Across the series switch at 1e-4 rad the pose moves no more than the angle change allows
  // (the end by at most L·Δθ, the rotation by Δθ).
  const double step = 2e-6;
  const Rigid3 below = BendEndToBendBase(Steering{1e-4 - step / 2, 0.0}, length_mm);
  const Rigid3 above = BendEndToBendBase(Steering{1e-4 + step / 2, 0.0}, length_mm);
  EXPECT_LT((below.translation() - above.translation()).norm(), length_mm * step);
  EXPECT_LT((below.linear() - above.linear()).norm(), 2.0 * step);
}

TEST(BendingTipTest, TipAxisBaseIsTheAxisPointNearestTheSensor) {
  const TipAxis axis = TrueTipAxis(DefaultWorldConfig().transducer);
  EXPECT_NEAR(axis.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(axis.base_mm.dot(axis.direction), 0.0, 1e-12);
  EXPECT_LT((axis.base_mm - Eigen::Vector3d(5.85, 0, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace emtrust::world
