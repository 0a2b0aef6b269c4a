#include "Core/Tracking/DetectionStatistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace emtrust {
namespace {

TEST(DetectionStatisticsTest, CountsOutcomesPerDistortionAgainstTheErrorLimit) {
  DetectionTable table(2.0);
  table.Add("none", false, 0.5);     // true negative
  table.Add("none", true, 1.0);      // false positive
  table.Add("static", true, 5.0);    // true positive
  table.Add("static", false, 2.5);   // false negative
  table.Add("static", true, 2.0);    // exactly at the limit: not erroneous → false positive
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_EQ(table.rows()[0].first, "none");
  const DetectionCounts& none = table.rows()[0].second;
  EXPECT_EQ(none.trueNegative, 1);
  EXPECT_EQ(none.falsePositive, 1);
  const DetectionCounts& stat = table.rows()[1].second;
  EXPECT_EQ(stat.truePositive, 1);
  EXPECT_EQ(stat.falseNegative, 1);
  EXPECT_EQ(stat.falsePositive, 1);
  EXPECT_DOUBLE_EQ(stat.Share(stat.truePositive), 1.0 / 3.0);
  const DetectionCounts all = table.Overall();
  EXPECT_EQ(all.total(), 5);
  EXPECT_EQ(all.falsePositive, 2);
}

TEST(DetectionStatisticsTest, ErrorStatisticsGiveMeanRmsAndMax) {
  ErrorStatistics errors;
  EXPECT_EQ(errors.rms(), 0.0);
  for (double e : {3.0, 4.0}) errors.Add(e);
  EXPECT_DOUBLE_EQ(errors.mean(), 3.5);
  EXPECT_DOUBLE_EQ(errors.rms(), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(errors.maximum, 4.0);
}

}  // namespace
}  // namespace emtrust
