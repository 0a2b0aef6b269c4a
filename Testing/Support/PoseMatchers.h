#pragma once

#include <gtest/gtest.h>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust::testing {

// Passes when `actual` and `expected` differ by at most `tolerance_mm` in translation and
// `tolerance_rad` in rotation angle; otherwise says by how much, so a failure explains itself.
// Use as EXPECT_TRUE(PosesNear(a, b, 1e-9, 1e-9)).
::testing::AssertionResult PosesNear(const Rigid3& actual, const Rigid3& expected,
                                     double tolerance_mm, double tolerance_rad);

// Translation distance (mm) and rotation angle (rad) between two poses.
double TranslationDistance_mm(const Rigid3& a, const Rigid3& b);
double RotationDistance_rad(const Rigid3& a, const Rigid3& b);

}  // namespace emtrust::testing
