// SameImageGeometry: the one comparison of a stream's image geometry (recorder, buffers, replay).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "IO/Sequence/ImageGeometry.h"

namespace emtrust {
namespace {

ImageGeometry BScan(double spacing_mm = 0.08) {
  ImageGeometry geometry;
  geometry.width = 820;
  geometry.height = 616;
  geometry.spacing = Eigen::Vector3d(spacing_mm, spacing_mm, 1.0);
  return geometry;
}

ImageGeometry WithSpacingX(ImageGeometry geometry, double x_mm) {
  geometry.spacing.x() = x_mm;
  return geometry;
}

// 1e-5 · 100000 is 1 exactly in double (checked below): differences of 1 are at the tolerance,
// and 2^-10 more or less is just outside or inside it, without rounding in the way.
TEST(ImageGeometry, SpacingAtTheToleranceIsTheSameJustOutsideItIsNot) {
  ASSERT_EQ(kGeometryTolerance * 100000.0, 1.0);
  const double step = std::ldexp(1.0, -10);
  const Eigen::Vector3d a(100000.0, 1.0, 1.0);
  EXPECT_TRUE(NearlyEqual(a, {99999.0, 1.0, 1.0}));          // at
  EXPECT_TRUE(NearlyEqual(a, {99999.0 + step, 1.0, 1.0}));   // just inside
  EXPECT_FALSE(NearlyEqual(a, {99999.0 - step, 1.0, 1.0}));  // just outside
  EXPECT_TRUE(NearlyEqual({99999.0, 1.0, 1.0}, a)) << "symmetric";
  EXPECT_FALSE(NearlyEqual({99999.0 - step, 1.0, 1.0}, a));
  // Every component on its own.
  EXPECT_FALSE(NearlyEqual({1.0, 1.0, 100000.0}, {1.0, 1.0, 99999.0 - step}));
  EXPECT_TRUE(NearlyEqual(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
}

TEST(ImageGeometry, PlusServersFloatJitterIsOneGeometryAChangeOfDepthIsAnother) {
  const ImageGeometry first = BScan(0.08);
  // Spacings a real PlusServer sent for 0.08 mm pixels, frame after frame.
  for (const double x_mm : {0.07999996, 0.07999993, 0.08000002056360245, 0.07999997586011887}) {
    EXPECT_TRUE(SameImageGeometry(first, WithSpacingX(first, x_mm))) << x_mm;
  }
  EXPECT_TRUE(SameImageGeometry(first, WithSpacingX(first, 0.08 * (1 + 0.9e-5))));
  EXPECT_FALSE(SameImageGeometry(first, WithSpacingX(first, 0.08 * (1 + 1.1e-5))));
  EXPECT_FALSE(SameImageGeometry(first, BScan(0.1)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SameImageGeometry(first, WithSpacingX(first, nan)));
}

TEST(ImageGeometry, SizeAndPixelFormatMustBeExactlyEqual) {
  const ImageGeometry first = BScan();
  ImageGeometry other = first;
  other.width = 821;
  EXPECT_FALSE(SameImageGeometry(first, other));
  other = first;
  other.height = 615;
  EXPECT_FALSE(SameImageGeometry(first, other));
  other = first;
  other.components = 3;
  EXPECT_FALSE(SameImageGeometry(first, other));
  other = first;
  other.elementType = ElementType::kUInt16;
  EXPECT_FALSE(SameImageGeometry(first, other));
  EXPECT_TRUE(SameImageGeometry(first, first));
}

TEST(ImageGeometry, OriginWithinTheToleranceOfItsLengthOrTheImagesExtent) {
  ImageGeometry first = BScan();  // 65.6 x 49.3 mm: an extent of 82 mm
  ImageGeometry other = first;
  first.origin = Eigen::Vector3d(1e-9, 0.0, 0.0);
  other.origin = Eigen::Vector3d(-1e-9, 0.0, 0.0);
  EXPECT_TRUE(SameImageGeometry(first, other)) << "an origin near zero, at the extent's scale";
  other.origin = Eigen::Vector3d(0.01, 0.0, 0.0);
  EXPECT_FALSE(SameImageGeometry(first, other));
  first.origin = Eigen::Vector3d(0.0, 0.0, 1000.0);
  other.origin = Eigen::Vector3d(0.0, 0.0, 1000.0 * (1 + 0.9e-5));
  EXPECT_TRUE(SameImageGeometry(first, other));
  other.origin = Eigen::Vector3d(0.0, 0.0, 1000.0 * (1 + 1.1e-5));
  EXPECT_FALSE(SameImageGeometry(first, other));
}

TEST(ImageGeometry, DirectionsWithinTheTolerance) {
  const ImageGeometry first = BScan();
  ImageGeometry other = first;
  other.direction(0, 1) = 0.9e-5;
  EXPECT_TRUE(SameImageGeometry(first, other));
  other.direction(0, 1) = 1e-3;
  EXPECT_FALSE(SameImageGeometry(first, other));
}

TEST(ImageGeometry, TheChangeIsSaidInWords) {
  ImageGeometry other = BScan(0.1);
  other.width = 640;
  EXPECT_EQ(DescribeGeometryChange(BScan(0.08), other),
            "size 820x616 -> 640x616, spacing 0.08 0.08 1 -> 0.1 0.1 1 mm");
  EXPECT_EQ(DescribeGeometryChange(BScan(), BScan(0.07999996)), "no change");
}

}  // namespace
}  // namespace emtrust
