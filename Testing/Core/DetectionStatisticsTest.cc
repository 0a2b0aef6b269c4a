#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/DetectionStatistics.h"

namespace emtrust {
namespace {

TEST(DetectionStatisticsTest, CountsOutcomesPerDistortionAgainstTheErrorLimit) {
  DetectionTable table(2.0);
  table.Add("none", false, 0.5, 0.5);    // true negative
  table.Add("none", true, 1.0, 0.5);     // false positive
  table.Add("static", true, 5.0, 1.0);   // true positive
  table.Add("static", false, 2.5, 1.0);  // false negative
  table.Add("static", true, 2.0, 4.0);   // exactly at the limit: not erroneous → false positive
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_EQ(table.rows()[0].distortion, "none");
  const DetectionCounts& none = table.rows()[0].counts;
  EXPECT_EQ(none.trueNegative, 1);
  EXPECT_EQ(none.falsePositive, 1);
  const DetectionCounts& stat = table.rows()[1].counts;
  EXPECT_EQ(stat.truePositive, 1);
  EXPECT_EQ(stat.falseNegative, 1);
  EXPECT_EQ(stat.falsePositive, 1);
  EXPECT_DOUBLE_EQ(stat.Share(stat.truePositive), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(table.rows()[1].error.maximum, 5.0);
  EXPECT_DOUBLE_EQ(table.rows()[1].correctedError.mean(), 2.0);
  const DetectionRow all = table.Overall();
  EXPECT_EQ(all.counts.total(), 5);
  EXPECT_EQ(all.counts.falsePositive, 2);
  EXPECT_EQ(all.error.count, 5);
  EXPECT_DOUBLE_EQ(all.correctedError.maximum, 4.0);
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
