// The PlusOpenIGTLinkServer part of PLUS device sets: PLUS's own file, EMTrust's PlusConfig
// folder, and malformed files that must fail with the element and attribute named.
#include <gtest/gtest.h>

#include <filesystem>

#include "Core/Geometry/InputError.h"
#include "DeviceTestData.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

PlusServerConfig Parse(const std::string& text) {
  return ReadPlusServerConfig(PlusConfiguration::Parse(text, "/data/set.xml"));
}

// The error a malformed file gives, or "" when it parses.
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Replaces every occurrence (opening and closing tags alike).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  EXPECT_NE(text.find(from), std::string::npos) << from;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

TEST(PlusServerConfig, ReadsPlusOwnNwirePhantomServer) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "PlusDeviceSet_Server_Sim_NwirePhantom.xml");
  const PlusServerConfig config = LoadPlusServerConfig(path);
  EXPECT_EQ(config.listeningPort, std::uint16_t(18944));
  EXPECT_TRUE(config.sendValidTransformsOnly);
  EXPECT_TRUE(config.sendTransforms);
  EXPECT_TRUE(config.sendImages);
  EXPECT_EQ(config.transformNames,
            (std::vector<std::string>{"ProbeToTracker", "ReferenceToTracker", "ProbeToReference"}));
  ASSERT_EQ(config.images.size(), 1u);
  EXPECT_EQ(config.images[0].DeviceName(), "Image_Reference");
  EXPECT_EQ(config.coordinateDefinitions.size(), 4u);
  ASSERT_TRUE(config.savedDataSource.has_value());
  // The recording it names, next to it in PLUS's data folder.
  EXPECT_EQ(std::filesystem::path(config.savedDataSource->sequenceFile),
            std::filesystem::path(path).parent_path() / "fCal_Test_Calibration_3NWires.igs.mha");
  EXPECT_TRUE(config.savedDataSource->repeat);
}

TEST(PlusServerConfig, DefaultsWhenAttributesAreAbsent) {
  const PlusServerConfig config =
      Parse(Replace(Replace(testing::SmallDeviceSet("r.igs.mha"), R"(ListeningPort="18999" )", ""),
                    R"(SendValidTransformsOnly="true" )", ""));
  EXPECT_FALSE(config.listeningPort.has_value());
  EXPECT_TRUE(config.sendValidTransformsOnly);
  EXPECT_EQ(config.savedDataSource->sequenceFile, "/data/r.igs.mha");
  EXPECT_FALSE(config.savedDataSource->repeat);
}

TEST(PlusServerConfig, MalformedFilesNameTheElementAndWhatWasExpected) {
  const std::string good = testing::SmallDeviceSet("r.igs.mha");
  ASSERT_EQ(ErrorOf(good), "");
  struct Case {
    std::string text;
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      {"<PlusConfiguration/>", {"/data/set.xml", "PlusOpenIGTLinkServer"}},
      {Replace(good, "DefaultClientInfo>", "OtherInfo>"), {"DefaultClientInfo"}},
      {Replace(good, "MessageTypes>", "Types>"), {"MessageTypes"}},
      {Replace(good, "18999", "70000"), {"ListeningPort", "70000", "line 5"}},
      {Replace(good, "18999", "port"), {"ListeningPort", "port"}},
      {Replace(good, R"(Type="IMAGE")", R"(Type="POSITION")"), {"<Message>", "POSITION"}},
      {Replace(good, R"(SendValidTransformsOnly="true")", R"(SendValidTransformsOnly="maybe")"),
       {"SendValidTransformsOnly", "maybe"}},
      {Replace(good, "StylusToTracker", "StylusTipToOpticalTracker"),
       {"<Transform>", "StylusTipToOpticalTracker", "20 characters"}},
      {Replace(good, "StylusToTracker", "Stylus"), {"<Transform>", "Name", "Stylus"}},
      {Replace(good, R"(EmbeddedTransformToFrame="Reference")",
               R"(EmbeddedTransformToFrame="OpticalReference")"),
       {"<Image>", "Image_OpticalReference"}},
      {Replace(good, R"(EmbeddedTransformToFrame="Reference")", ""),
       {"<Image>", "EmbeddedTransformToFrame"}},
      {Replace(good, "<PlusOpenIGTLinkServer", "<PlusOpenIGTLinkServer <"), {"/data/set.xml"}},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    ASSERT_NE(error, "") << c.text;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    for (const std::string& word : c.mentions) {
      EXPECT_NE(error.find(word), std::string::npos) << "'" << word << "' not in: " << error;
    }
  }
}

TEST(PlusServerConfig, AMissingFileIsNamed) {
  try {
    LoadPlusServerConfig("/nonexistent/set.xml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/set.xml"), std::string::npos);
  }
}

// Every device set shipped in PlusConfig/ parses, and serves what EMTrust's logic connects to.
TEST(PlusServerConfig, EveryFileOfThePlusConfigFolderParses) {
  const std::vector<std::string> expected = {
      "ShaftBodyToTracker", "EmBodyToTracker",  "LapBodyToTracker", "TelescopeToTracker",
      "TipBodyToTracker",   "ShaftToEmTracker", "TipToEmTracker"};
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(EMTRUST_PLUSCONFIG_DIR)) {
    if (entry.path().extension() != ".xml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    const PlusConfiguration configuration = PlusConfiguration::Load(entry.path().string());
    const PlusServerConfig config = ReadPlusServerConfig(configuration);
    EXPECT_EQ(config.listeningPort.value_or(0), 18944);
    EXPECT_TRUE(config.sendTransforms && config.sendImages);
    EXPECT_EQ(config.transformNames, expected);
    // The B-scan always; the hardware set serves the laparoscope on a second server.
    ASSERT_FALSE(config.images.empty());
    EXPECT_EQ(config.images[0].DeviceName(), "Image_Image");
  }
  EXPECT_GE(files, 3);
}

}  // namespace
}  // namespace emtrust
