#include "Support/PoseMatchers.h"

namespace emtrust::testing {

double TranslationDistance_mm(const Rigid3& a, const Rigid3& b) {
  return (a.translation() - b.translation()).norm();
}

double RotationDistance_rad(const Rigid3& a, const Rigid3& b) {
  return RotationAngle(Eigen::Matrix3d(a.linear().transpose() * b.linear()));
}

::testing::AssertionResult PosesNear(const Rigid3& actual, const Rigid3& expected,
                                     double tolerance_mm, double tolerance_rad) {
  const double translation = TranslationDistance_mm(actual, expected);
  const double rotation = RotationDistance_rad(actual, expected);
  if (translation <= tolerance_mm && rotation <= tolerance_rad) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "poses differ by " << translation << " mm (tolerance " << tolerance_mm << ") and "
         << rotation << " rad (tolerance " << tolerance_rad << ")\nactual:\n"
         << actual.matrix() << "\nexpected:\n"
         << expected.matrix();
}

}  // namespace emtrust::testing
