#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Core/Geometry/MatrixText.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

TEST(MatrixTextTest, RoundTripsEveryBit) {
  testing::Random random(40);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix4d m = testing::RandomPose(random, 1e3).matrix();
    Eigen::Matrix4d back;
    ASSERT_TRUE(ParseMatrix16(FormatMatrix16(m), &back));
    EXPECT_EQ(back, m);
  }
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(3.0), "3");
}

TEST(MatrixTextTest, ReadsPlusLayoutsWithAnyWhiteSpace) {
  Eigen::Matrix4d m;
  ASSERT_TRUE(ParseMatrix16("\n  1 0 0 +14.8\n 0 1 0 -2e1\t0 0 1 0.5\r\n 0 0 0 1 \n", &m));
  EXPECT_EQ(m(0, 3), 14.8);
  EXPECT_EQ(m(1, 3), -20.0);
  EXPECT_EQ(m(3, 3), 1.0);
  ASSERT_TRUE(ParseMatrix16("nan 0 0 0 0 1 0 0 0 0 1 0 0 0 0 inf", &m));
  EXPECT_TRUE(std::isnan(m(0, 0)));
  EXPECT_TRUE(std::isinf(m(3, 3)));
}

TEST(MatrixTextTest, RejectsWrongCountsAndNonNumbers) {
  Eigen::Matrix4d m;
  EXPECT_FALSE(ParseMatrix16("", &m));
  EXPECT_FALSE(ParseMatrix16("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0", &m));      // 15
  EXPECT_FALSE(ParseMatrix16("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 0", &m));  // 17
  EXPECT_FALSE(ParseMatrix16("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 abc", &m));
  EXPECT_FALSE(ParseMatrix16("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1,0", &m));
  double value = 0.0;
  EXPECT_FALSE(ParseNumber("1.5s", &value));
  EXPECT_TRUE(ParseNumber(" -0.25 ", &value));
  EXPECT_EQ(value, -0.25);
}

}  // namespace
}  // namespace emtrust
