#include <gtest/gtest.h>

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;

TEST(CalibrationFileTest, RoundTripsExactly) {
  testing::Random random(50);
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = testing::RandomPose(random, 100.0);
  calibration.emTrackerToEmBody = testing::RandomPose(random, 100.0);
  calibration.shaftToShaftBodyError_mm = 0.31;
  calibration.distrustThreshold = 6.25;
  calibration.rotationWeight_mmPerDeg = 2.0;
  calibration.redundancyMethod = RedundancyMethod::kRigid;
  calibration.maxPoseGap_s = 0.05;
  calibration.tipToTipBody = testing::RandomPose(random, 50.0);
  calibration.tipToTipBodyError_mm = 1.25;
  BendingCalibrationRecord bending;
  bending.model = {testing::RandomPose(random, 20.0), testing::RandomPose(random, 20.0), 28.5};
  bending.minimum = {-1.2, -1.1};
  bending.maximum = {1.25, 1.0};
  bending.residualRms_mm = 1.5;
  bending.residualRms_deg = 0.4;
  bending.tipNoise_mm = 1.75;
  bending.tipNoise_deg = 0.375;
  bending.tipDistrustThreshold_mm = 3.125;
  bending.falseAlarmRate = 0.02;
  bending.distrustSource = DistrustSource::kShaft;
  calibration.bending = bending;
  PlusConfiguration configuration;
  WriteCalibration(calibration, &configuration);

  const EMTrustCalibration back =
      ReadCalibration(PlusConfiguration::Parse(configuration.ToString(), "calib.xml"));
  ASSERT_TRUE(back.shaftToShaftBody && back.emTrackerToEmBody);
  EXPECT_TRUE(PosesNear(*back.shaftToShaftBody, *calibration.shaftToShaftBody, 1e-12, 1e-12));
  EXPECT_TRUE(PosesNear(*back.emTrackerToEmBody, *calibration.emTrackerToEmBody, 1e-12, 1e-12));
  EXPECT_EQ(back.shaftToShaftBodyError_mm, 0.31);
  EXPECT_EQ(back.distrustThreshold, 6.25);
  EXPECT_EQ(back.rotationWeight_mmPerDeg, 2.0);
  EXPECT_EQ(back.redundancyMethod, RedundancyMethod::kRigid);
  EXPECT_EQ(back.maxPoseGap_s, 0.05);
  ASSERT_TRUE(back.tipToTipBody);
  EXPECT_TRUE(PosesNear(*back.tipToTipBody, *calibration.tipToTipBody, 1e-12, 1e-12));
  EXPECT_EQ(back.tipToTipBodyError_mm, 1.25);
  ASSERT_TRUE(back.bending);
  EXPECT_TRUE(
      PosesNear(back.bending->model.bendBaseToShaft, bending.model.bendBaseToShaft, 1e-12, 1e-12));
  EXPECT_TRUE(
      PosesNear(back.bending->model.tipToBendEnd, bending.model.tipToBendEnd, 1e-12, 1e-12));
  EXPECT_EQ(back.bending->model.length_mm, 28.5);
  EXPECT_NEAR(back.bending->minimum.a_rad, -1.2, 1e-12);
  EXPECT_NEAR(back.bending->maximum.b_rad, 1.0, 1e-12);
  EXPECT_EQ(back.bending->residualRms_deg, 0.4);
  EXPECT_EQ(back.bending->tipNoise_mm, 1.75);
  EXPECT_EQ(back.bending->tipNoise_deg, 0.375);
  EXPECT_EQ(back.bending->tipDistrustThreshold_mm, 3.125);
  EXPECT_EQ(back.bending->falseAlarmRate, 0.02);
  EXPECT_EQ(back.bending->distrustSource, DistrustSource::kShaft);
  const std::optional<TipEstimatorSettings> tip = MakeTipEstimatorSettings(back);
  ASSERT_TRUE(tip);
  EXPECT_EQ(tip->source, DistrustSource::kShaft);
  EXPECT_EQ(tip->threshold_mm, 3.125);
  EXPECT_EQ(tip->fit.noise_mm, 1.75);
  EXPECT_NE(configuration.ToString().find("<Transform From=\"Tip\" To=\"TipBody\" Matrix=\""),
            std::string::npos);
  EXPECT_NE(configuration.ToString().find("<Transform From=\"Shaft\" To=\"ShaftBody\" Matrix=\""),
            std::string::npos);
}

TEST(CalibrationFileTest, AcceptsTheInverseDirection) {
  const std::string text =
      "<PlusConfiguration><CoordinateDefinitions>"
      "<Transform From=\"ShaftBody\" To=\"Shaft\" Matrix=\"1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1\"/>"
      "</CoordinateDefinitions></PlusConfiguration>";
  const EMTrustCalibration calibration = ReadCalibration(PlusConfiguration::Parse(text, "c.xml"));
  ASSERT_TRUE(calibration.shaftToShaftBody);
  EXPECT_EQ(calibration.shaftToShaftBody->translation().x(), -5.0);
  EXPECT_FALSE(calibration.emTrackerToEmBody);
}

TEST(CalibrationFileTest, RejectsNonRigidTransformsAndBadParameters) {
  const std::string scaled =
      "<PlusConfiguration><CoordinateDefinitions>"
      "<Transform From=\"Shaft\" To=\"ShaftBody\" Matrix=\"2 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1\"/>"
      "</CoordinateDefinitions></PlusConfiguration>";
  try {
    ReadCalibration(PlusConfiguration::Parse(scaled, "c.xml"));
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("c.xml: CoordinateDefinitions: ShaftToShaftBody"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(
      ReadCalibration(PlusConfiguration::Parse(
          "<PlusConfiguration><EMTrust RedundancyMethod=\"Best\"/></PlusConfiguration>", "c.xml")),
      InputError);
  EXPECT_THROW(
      ReadCalibration(PlusConfiguration::Parse(
          "<PlusConfiguration><EMTrust MaxPoseGapSec=\"0\"/></PlusConfiguration>", "c.xml")),
      InputError);
  EXPECT_THROW(
      ReadCalibration(PlusConfiguration::Parse(
          "<PlusConfiguration><EMTrust DistrustThreshold=\"-1\"/></PlusConfiguration>", "c.xml")),
      InputError);
}

TEST(CalibrationFileTest, RejectsABendingModelWithoutItsRangeOrWithABadThreshold) {
  const std::string transforms =
      "<CoordinateDefinitions>"
      "<Transform From=\"BendBase\" To=\"Shaft\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/>"
      "<Transform From=\"Tip\" To=\"BendEnd\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/>"
      "</CoordinateDefinitions>";
  const auto read = [&](const std::string& attributes) {
    return ReadCalibration(PlusConfiguration::Parse("<PlusConfiguration>" + transforms +
                                                        "<EMTrustBending LengthMm=\"30\" " +
                                                        attributes + "/></PlusConfiguration>",
                                                    "c.xml"));
  };
  const std::string range = "MinADeg=\"-70\" MaxADeg=\"70\" MinBDeg=\"-70\" MaxBDeg=\"70\" ";
  EXPECT_NO_THROW(read(range));
  EXPECT_FALSE(read(range).bending->tipDistrustThreshold_mm);
  EXPECT_EQ(MakeTipEstimatorSettings(read(range))->source, DistrustSource::kShaft)
      << "no threshold: the state stays with delta";
  EXPECT_THROW(read(""), InputError);
  EXPECT_THROW(read(range + "TipDistrustThresholdMm=\"-2\""), InputError);
  EXPECT_THROW(read(range + "DistrustSource=\"Both\""), InputError);
}

TEST(CalibrationFileTest, DistrustSettingsNeedTheHandEyeResult) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = Rigid3::Identity();
  try {
    MakeDistrustSettings(calibration, "c.xml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("c.xml: Transform From=\"EmTracker\" To=\"EmBody\""),
              std::string::npos);
  }
  calibration.emTrackerToEmBody = Rigid3::Identity();
  calibration.distrustThreshold = 3.0;
  EXPECT_EQ(MakeDistrustSettings(calibration, "c.xml").threshold, 3.0);
}

}  // namespace
}  // namespace emtrust
