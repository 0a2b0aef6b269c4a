#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "Core/Geometry/InputError.h"
#include "IO/Config/PlusConfiguration.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    PlusConfiguration configuration = PlusConfiguration::Parse(text, "bad.xml");
    configuration.CoordinateDefinitions();
    configuration.DeviceTimeOffset_s("Tracker");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PlusConfigurationTest, ReadsEveryPlusDeviceSetFile) {
  const std::string folder = testing::PlusDataFolder();
  if (!std::filesystem::is_directory(folder)) {
    GTEST_SKIP() << testing::PlusDataMissingMessage("PlusDeviceSet_*.xml");
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("PlusDeviceSet_", 0) != 0 || entry.path().extension() != ".xml") continue;
    SCOPED_TRACE(name);
    const PlusConfiguration configuration = PlusConfiguration::Load(entry.path().string());
    EXPECT_NO_THROW(configuration.CoordinateDefinitions());
    ++files;
  }
  EXPECT_GE(files, 4);
}

TEST(PlusConfigurationTest, ReadsKnownValuesFromARealDeviceSet) {
  EMTRUST_REQUIRE_PLUS_DATA(path,
                            "PlusDeviceSet_Server_Ultrasonix_L14-5_Ascension3DG_calibrated.xml");
  const PlusConfiguration configuration = PlusConfiguration::Load(path);
  const auto transducerToProbe = configuration.FindCoordinateDefinition("Transducer", "Probe");
  ASSERT_TRUE(transducerToProbe.has_value());
  EXPECT_DOUBLE_EQ(transducerToProbe->matrix(0, 3), 14.8449);
  EXPECT_DOUBLE_EQ(transducerToProbe->matrix(1, 0), -1.0);
  EXPECT_EQ(configuration.DeviceTimeOffset_s("VideoDevice"), -0.2976);
  EXPECT_EQ(configuration.DeviceTimeOffset_s("TrackerDevice"), 0.0);
  EXPECT_FALSE(configuration.DeviceTimeOffset_s("NoSuchDevice").has_value());
}

TEST(PlusConfigurationTest, UpdatesInPlaceAndKeepsTheRest) {
  EMTRUST_REQUIRE_PLUS_DATA(path,
                            "PlusDeviceSet_Server_Ultrasonix_L14-5_Ascension3DG_calibrated.xml");
  PlusConfiguration configuration = PlusConfiguration::Load(path);
  CoordinateDefinition definition;
  definition.from = "Shaft";
  definition.to = "ShaftBody";
  definition.matrix(0, 3) = 12.5;
  definition.error = 0.25;
  configuration.SetCoordinateDefinition(definition);
  configuration.SetDeviceTimeOffset_s("VideoDevice", -0.125);
  configuration.SetNumberAttribute("EMTrust", "DistrustThreshold", 4.5);

  const std::string saved =
      (std::filesystem::temp_directory_path() / "emtrust_config.xml").string();
  configuration.Save(saved);
  const PlusConfiguration back = PlusConfiguration::Load(saved);
  EXPECT_EQ(back.CoordinateDefinitions().size(), 2u);
  EXPECT_EQ(back.FindCoordinateDefinition("Shaft", "ShaftBody")->matrix(0, 3), 12.5);
  EXPECT_EQ(back.FindCoordinateDefinition("Shaft", "ShaftBody")->error, 0.25);
  EXPECT_EQ(back.DeviceTimeOffset_s("VideoDevice"), -0.125);
  EXPECT_EQ(back.NumberAttribute("EMTrust", "DistrustThreshold"), 4.5);
  EXPECT_EQ(back.Attribute("PlusOpenIGTLinkServer", "ListeningPort"), "18944");
  EXPECT_NE(back.ToString().find("ImageToTransducerTransformName"), std::string::npos);
  std::remove(saved.c_str());
}

TEST(PlusConfigurationTest, ListsItsDevicesInFileOrder) {
  PlusConfiguration configuration = PlusConfiguration::Parse(
      "<PlusConfiguration><DataCollection><Device Id=\"Tracker\"/><Device/>"
      "<Device Id=\"Video\" LocalTimeOffsetSec=\"-0.1\"/></DataCollection></PlusConfiguration>",
      "set.xml");
  EXPECT_EQ(configuration.DeviceIds(), (std::vector<std::string>{"Tracker", "Video"}));
  configuration.SetDeviceTimeOffset_s("Em", 0.02);
  EXPECT_EQ(configuration.DeviceIds(), (std::vector<std::string>{"Tracker", "Video", "Em"}));
  EXPECT_TRUE(PlusConfiguration().DeviceIds().empty());
}

TEST(PlusConfigurationTest, ReplacingATransformReplacesEitherDirection) {
  PlusConfiguration configuration;
  CoordinateDefinition definition;
  definition.from = "A";
  definition.to = "B";
  configuration.SetCoordinateDefinition(definition);
  definition.from = "B";
  definition.to = "A";
  configuration.SetCoordinateDefinition(definition);
  ASSERT_EQ(configuration.CoordinateDefinitions().size(), 1u);
  EXPECT_EQ(configuration.CoordinateDefinitions()[0].from, "B");
}

TEST(PlusConfigurationTest, BadFilesGiveErrorsThatSayWhereAndWhat) {
  EXPECT_NE(ErrorOf("<PlusConfiguration><Broken").find("bad.xml: line 1"), std::string::npos);
  EXPECT_EQ(ErrorOf("<Other/>"),
            "bad.xml: root element: expected <PlusConfiguration>, got <Other>");
  EXPECT_EQ(ErrorOf("<PlusConfiguration>\n<CoordinateDefinitions>\n"
                    "<Transform From=\"A\" To=\"B\" Matrix=\"1 0 0 0 abc\"/>\n"
                    "</CoordinateDefinitions></PlusConfiguration>"),
            "bad.xml: line 3: <Transform>: Matrix: expected 16 finite numbers, got 1 0 0 0 abc");
  EXPECT_NE(ErrorOf("<PlusConfiguration><CoordinateDefinitions><Transform To=\"B\" "
                    "Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions>"
                    "</PlusConfiguration>")
                .find("From/To"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<PlusConfiguration><CoordinateDefinitions><Transform From=\"A\" To=\"B\" "
                    "Matrix=\"nan 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions>"
                    "</PlusConfiguration>")
                .find("16 finite numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<PlusConfiguration><DataCollection><Device Id=\"Tracker\" "
                    "LocalTimeOffsetSec=\"soon\"/></DataCollection></PlusConfiguration>")
                .find("LocalTimeOffsetSec: expected a number of seconds, got soon"),
            std::string::npos);
  try {
    PlusConfiguration::Load("/nonexistent/calib.xml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "/nonexistent/calib.xml: expected a readable PLUS configuration file, got no "
                 "such file");
  }
}

}  // namespace
}  // namespace emtrust
