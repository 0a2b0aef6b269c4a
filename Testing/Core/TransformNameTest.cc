#include <gtest/gtest.h>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/TransformName.h"

namespace emtrust {
namespace {

TEST(TransformNameTest, ParsesPlusNames) {
  const TransformName name = TransformName::Parse("ShaftBodyToTracker");
  EXPECT_EQ(name.from, "ShaftBody");
  EXPECT_EQ(name.to, "Tracker");
  EXPECT_EQ(name.ToString(), "ShaftBodyToTracker");
  EXPECT_EQ(name.Inverse().ToString(), "TrackerToShaftBody");
}

TEST(TransformNameTest, FindsTheOneValidToAmongSeveral) {
  EXPECT_EQ(TransformName::Parse("ToolToTracker").from, "Tool");
  EXPECT_EQ(TransformName::Parse("TipToEmTracker").to, "EmTracker");
  EXPECT_EQ(TransformName::Parse("StylusTipToReference").from, "StylusTip");
  EXPECT_EQ(TransformName::Parse("TopToTracker").from, "Top");
}

TEST(TransformNameTest, RejectsNamesWithoutAUniqueSplit) {
  TransformName name;
  for (const char* bad : {"", "To", "Tracker", "ProbeTo", "ToTracker", "probeToTracker",
                          "ProbeTotracker", "AToBToC", "Probe To Tracker"}) {
    EXPECT_FALSE(TransformName::TryParse(bad, &name)) << bad;
  }
  EXPECT_THROW(TransformName::Parse("probe_to_tracker"), InputError);
}

TEST(TransformNameTest, EnforcesTheTwentyCharacterWireLimit) {
  EXPECT_TRUE(FitsOnWire("TelescopeToTracker"));
  EXPECT_TRUE(FitsOnWire("TipRedundToTracker"));
  EXPECT_TRUE(FitsOnWire("12345678901234567890"));
  EXPECT_FALSE(FitsOnWire("123456789012345678901"));
  EXPECT_FALSE(FitsOnWire(""));
  EXPECT_NO_THROW(RequireWireName("TipVisionToTracker", "test"));
  try {
    RequireWireName("TipVisionCorrectedToTracker", "PlusConfig.xml: TransformNames");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "PlusConfig.xml: TransformNames: device name 'TipVisionCorrectedToTracker': "
                 "expected 1 to 20 characters, got 27 characters");
  }
}

}  // namespace
}  // namespace emtrust
