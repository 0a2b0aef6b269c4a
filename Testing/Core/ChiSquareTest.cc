// The χ² distribution against tabulated quantiles (NIST/SEMATECH e-Handbook, Table 1.3.6.7.4)
// and its closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/ChiSquare.h"

namespace emtrust {
namespace {

TEST(ChiSquare, QuantilesMatchTheTables) {
  EXPECT_NEAR(ChiSquareQuantile(1, 0.95), 3.841, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(2, 0.95), 5.991, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(3, 0.999), 16.266, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(4, 0.99), 13.277, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(4, 0.999), 18.467, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(6, 0.999), 22.458, 1e-3);
}

TEST(ChiSquare, CdfHasItsClosedFormsAndInvertsTheQuantile) {
  for (double x : {0.1, 1.0, 4.0, 20.0}) {
    EXPECT_NEAR(ChiSquareCdf(2, x), 1.0 - std::exp(-x / 2.0), 1e-14);
    EXPECT_NEAR(ChiSquareCdf(4, x), 1.0 - std::exp(-x / 2.0) * (1.0 + x / 2.0), 1e-14);
    EXPECT_NEAR(ChiSquareCdf(1, x), std::erf(std::sqrt(x / 2.0)), 1e-14);
  }
  for (int dof = 1; dof <= 12; ++dof) {
    for (double p : {0.01, 0.5, 0.99, 0.999999}) {
      EXPECT_NEAR(ChiSquareCdf(dof, ChiSquareQuantile(dof, p)), p, 1e-10) << dof << " " << p;
    }
  }
  EXPECT_EQ(ChiSquareCdf(3, 0.0), 0.0);
  EXPECT_EQ(ChiSquareCdf(3, -1.0), 0.0);
}

}  // namespace
}  // namespace emtrust
