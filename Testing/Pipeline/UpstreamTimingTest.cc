// Who adds the device time offsets (`emtrust run --upstream-timing`, --upstream-config): the
// choice, its warnings and the offset lines run prints.
#include <gtest/gtest.h>

#include "Pipeline/OnlineSettings.h"
#include "Pipeline/UpstreamTiming.h"

namespace emtrust {
namespace {

PlusConfiguration Calibration(double em_s) {
  PlusConfiguration calibration =
      PlusConfiguration::Parse("<PlusConfiguration version=\"2.1\"/>", "calibration.xml");
  if (em_s != 0.0) calibration.SetDeviceTimeOffset_s(devices::kEm, em_s);
  return calibration;
}

PlusConfiguration DeviceSet(const std::string& devices) {
  return PlusConfiguration::Parse("<PlusConfiguration version=\"2.1\"><DataCollection>" + devices +
                                      "</DataCollection></PlusConfiguration>",
                                  "set.xml");
}

TEST(UpstreamTiming, ParsedFromItsTwoWordsOnly) {
  EXPECT_EQ(ParseUpstreamTiming("raw"), UpstreamTiming::kRaw);
  EXPECT_EQ(ParseUpstreamTiming("corrected"), UpstreamTiming::kCorrected);
  EXPECT_FALSE(ParseUpstreamTiming("Raw"));
  EXPECT_FALSE(ParseUpstreamTiming(""));
  EXPECT_STREQ(ToString(UpstreamTiming::kCorrected), "corrected");
}

TEST(UpstreamTiming, ADeviceSetIsCorrectedWhenADeviceCarriesANonZeroOffset) {
  EXPECT_EQ(TimingOfDeviceSet(DeviceSet(R"(<Device Id="Tracker" LocalTimeOffsetSec="-0.03"/>)")),
            UpstreamTiming::kCorrected);
  EXPECT_EQ(TimingOfDeviceSet(DeviceSet(R"(<Device Id="Tracker" LocalTimeOffsetSec="0.0"/>)")),
            UpstreamTiming::kRaw);
  EXPECT_EQ(TimingOfDeviceSet(DeviceSet(R"(<Device Id="Tracker"/>)")), UpstreamTiming::kRaw);
}

TEST(UpstreamTiming, CorrectedLeavesThePipelineNoOffsetsRawKeepsThem) {
  OnlineSettings settings;
  settings.distrust.opticalTimeOffset_s = 0.01;
  settings.emTimeOffset_s = -0.03;
  settings.ultrasoundTimeOffset_s = 0.02;
  settings.videoTimeOffset_s = 0.04;
  OnlineSettings raw = settings;
  ApplyUpstreamTiming(UpstreamTiming::kRaw, &raw);
  EXPECT_EQ(raw.emTimeOffset_s, -0.03);
  ApplyUpstreamTiming(UpstreamTiming::kCorrected, &settings);
  EXPECT_EQ(settings.distrust.opticalTimeOffset_s, 0.0);
  EXPECT_EQ(settings.emTimeOffset_s, 0.0);
  EXPECT_EQ(settings.ultrasoundTimeOffset_s, 0.0);
  EXPECT_EQ(settings.videoTimeOffset_s, 0.0);
}

TEST(UpstreamTiming, TheDefaultIsRawAndWarnsOnceWhenTheCalibrationHasOffsets) {
  const TimingDecision decision = DecideUpstreamTiming(Calibration(-0.035), std::nullopt, nullptr);
  EXPECT_EQ(decision.timing, UpstreamTiming::kRaw);
  ASSERT_EQ(decision.warnings.size(), 1u);
  EXPECT_NE(decision.warnings[0].find("--upstream-timing"), std::string::npos);
  EXPECT_EQ(decision.offsets,
            (std::vector<std::string>{"OpticalTrackerDevice offset none",
                                      "EmTrackerDevice offset -0.035 s (applied here)",
                                      "UltrasoundDevice offset none", "VideoDevice offset none"}));
  EXPECT_TRUE(DecideUpstreamTiming(Calibration(0.0), std::nullopt, nullptr).warnings.empty());
  EXPECT_TRUE(
      DecideUpstreamTiming(Calibration(-0.035), UpstreamTiming::kRaw, nullptr).warnings.empty());
}

TEST(UpstreamTiming, TheUpstreamsDeviceSetDecidesUnlessTheOptionIsGiven) {
  const PlusConfiguration applying =
      DeviceSet(R"(<Device Id="EmTrackerDevice" LocalTimeOffsetSec="-0.035"/>)");
  TimingDecision decision = DecideUpstreamTiming(Calibration(-0.035), std::nullopt, &applying);
  EXPECT_EQ(decision.timing, UpstreamTiming::kCorrected);
  EXPECT_TRUE(decision.warnings.empty());
  EXPECT_EQ(decision.offsets[1], "EmTrackerDevice offset -0.035 s (applied upstream)");

  decision = DecideUpstreamTiming(Calibration(-0.035), UpstreamTiming::kRaw, &applying);
  EXPECT_EQ(decision.timing, UpstreamTiming::kRaw);
  ASSERT_EQ(decision.warnings.size(), 1u);
  EXPECT_EQ(decision.warnings[0], "warning: --upstream-timing raw, though set.xml says corrected");

  const PlusConfiguration plain = DeviceSet(R"(<Device Id="EmTrackerDevice"/>)");
  EXPECT_EQ(DecideUpstreamTiming(Calibration(-0.035), std::nullopt, &plain).timing,
            UpstreamTiming::kRaw);
}

TEST(UpstreamTiming, OffsetsThatDifferBetweenCalibrationAndUpstreamAreSaid) {
  const PlusConfiguration applying =
      DeviceSet(R"(<Device Id="EmTrackerDevice" LocalTimeOffsetSec="-0.03"/>
                   <Device Id="VideoDevice" LocalTimeOffsetSec="-0.3"/>)");
  const TimingDecision decision =
      DecideUpstreamTiming(Calibration(-0.035), std::nullopt, &applying);
  ASSERT_EQ(decision.warnings.size(), 1u);
  EXPECT_EQ(decision.warnings[0],
            "warning: EmTrackerDevice offset -0.035 s in calibration.xml, -0.03 s applied upstream "
            "(set.xml)");
  EXPECT_EQ(decision.offsets[1], "EmTrackerDevice offset -0.03 s (applied upstream)");
  EXPECT_EQ(decision.offsets[3], "VideoDevice offset -0.3 s (applied upstream)");
  const PlusConfiguration other =
      DeviceSet(R"(<Device Id="TrackerDevice" LocalTimeOffsetSec="-0.03"/>)");
  EXPECT_EQ(DecideUpstreamTiming(Calibration(-0.035), std::nullopt, &other).offsets[1],
            "EmTrackerDevice offset -0.035 s in the calibration, not added (the upstream's "
            "timestamps are corrected)");
}

}  // namespace
}  // namespace emtrust
