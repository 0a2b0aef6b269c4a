#include <gtest/gtest.h>

#include "Simulation/EmField/DipoleField.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::Random;
using testing::RandomUnitVector;

TEST(DipoleFieldTest, FieldOnAndAcrossTheAxisIsTheTextbookOne) {
  // On the axis the field is 2m/r³ along m; across it, −m/r³.
  const Eigen::Vector3d m(0.0, 0.0, 1.0);
  EXPECT_LT((DipoleKernel(Eigen::Vector3d(0, 0, 10)) * m - Eigen::Vector3d(0, 0, 2e-3)).norm(),
            1e-18);
  EXPECT_LT((DipoleKernel(Eigen::Vector3d(10, 0, 0)) * m - Eigen::Vector3d(0, 0, -1e-3)).norm(),
            1e-18);
}

TEST(DipoleFieldTest, KernelIsSymmetricAndTraceless) {
  Random random(1);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d k = DipoleKernel(300.0 * RandomUnitVector(random));
    EXPECT_LT((k - k.transpose()).norm(), 1e-22);
    EXPECT_LT(std::abs(k.trace()), 1e-22);
  }
}

TEST(DipoleFieldTest, JacobianMatchesFiniteDifferencesAndIsCurlAndDivergenceFree) {
  Random random(2);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d m = RandomUnitVector(random);
    const Eigen::Vector3d r = 250.0 * RandomUnitVector(random);
    const Eigen::Matrix3d jacobian = DipoleFieldJacobian(m, r);
    Eigen::Matrix3d numeric;
    const double h_mm = 1e-3;
    for (int b = 0; b < 3; ++b) {
      const Eigen::Vector3d step = h_mm * Eigen::Vector3d::Unit(b);
      numeric.col(b) = (DipoleKernel(r + step) * m - DipoleKernel(r - step) * m) / (2.0 * h_mm);
    }
    // |B| ~ 1/r³ ~ 6e-8 and |∂B| ~ 3|B|/r; central differences err by ~ h² |∂³B| ~ 1e-22.
    EXPECT_LT((jacobian - numeric).norm(), 1e-18);
    EXPECT_LT((jacobian - jacobian.transpose()).norm(), 1e-24);  // curl-free
    EXPECT_LT(std::abs(jacobian.trace()), 1e-24);                // divergence-free
  }
}

}  // namespace
}  // namespace emtrust
