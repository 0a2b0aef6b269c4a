// The `<DataCollection><Device>` list of PLUS device sets, as RequestDeviceIds and the capture
// commands see it: PLUS's own files, and malformed ones that must fail naming what is wrong.
#include <gtest/gtest.h>

#include "Core/Geometry/InputError.h"
#include "IGTL/Devices/DeviceList.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

std::vector<ListedDevice> Parse(const std::string& devices) {
  return ReadDeviceList(
      PlusConfiguration::Parse("<PlusConfiguration version=\"2.1\">\n<DataCollection>\n" + devices +
                                   "</DataCollection>\n</PlusConfiguration>\n",
                               "/data/set.xml"));
}

// The error a malformed list gives, or "" when it parses.
std::string ErrorOf(const std::string& devices) {
  try {
    Parse(devices);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

std::vector<std::string> Ids(const std::vector<ListedDevice>& devices) {
  std::vector<std::string> ids;
  for (const ListedDevice& device : devices) ids.push_back(device.id);
  return ids;
}

TEST(DeviceList, ReadsPlusOwnNwirePhantomDevices) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "PlusDeviceSet_Server_Sim_NwirePhantom.xml");
  const std::vector<ListedDevice> devices = ReadDeviceList(PlusConfiguration::Load(path));
  ASSERT_EQ(Ids(devices), (std::vector<std::string>{"TrackedVideoDevice", "CaptureDevice",
                                                    "VolumeReconstructorDevice"}));
  EXPECT_EQ(devices[0].type, "SavedDataSource");
  EXPECT_EQ(devices[0].outputChannels, std::vector<std::string>{"TrackedVideoStream"});
  EXPECT_FALSE(devices[0].capture.has_value());
  EXPECT_EQ(devices[1].type, "VirtualCapture");
  EXPECT_TRUE(devices[1].outputChannels.empty());  // input channels are not listed
  ASSERT_TRUE(devices[1].capture.has_value());
  EXPECT_EQ(devices[1].capture->baseFilename, "RecordingTest.igs.mha");
  EXPECT_FALSE(devices[1].capture->enableCapturingOnStart);
  EXPECT_EQ(devices[2].type, "VirtualVolumeReconstructor");
}

TEST(DeviceList, ReadsPlusOwnTrackerAndUltrasoundDeviceSets) {
  EMTRUST_REQUIRE_PLUS_DATA(trackers, "PlusDeviceSet_Server_NDIAurora_NDIPolaris.xml");
  const std::vector<ListedDevice> mixed = ReadDeviceList(PlusConfiguration::Load(trackers));
  ASSERT_EQ(Ids(mixed),
            (std::vector<std::string>{"EmTracker", "OpticalTracker", "CombinedTracker"}));
  EXPECT_EQ(mixed[2].type, "VirtualMixer");
  EXPECT_EQ(mixed[2].outputChannels, std::vector<std::string>{"CombinedTrackerStream"});

  EMTRUST_REQUIRE_PLUS_DATA(ultrasound,
                            "PlusDeviceSet_Server_Ultrasonix_L14-5_Ascension3DG_calibrated.xml");
  const std::vector<ListedDevice> scanner = ReadDeviceList(PlusConfiguration::Load(ultrasound));
  ASSERT_EQ(Ids(scanner),
            (std::vector<std::string>{"TrackerDevice", "VideoDevice", "TrackedVideoDevice",
                                      "CaptureDevice", "VolumeReconstructorDevice"}));
  EXPECT_EQ(scanner[1].outputChannels, std::vector<std::string>{"VideoStream"});
  ASSERT_TRUE(scanner[3].capture.has_value());
  EXPECT_EQ(scanner[3].capture->baseFilename, "Recording.igs.mhd");
}

TEST(DeviceList, CaptureSettingsAndTheirDefaults) {
  const std::vector<ListedDevice> devices = Parse(
      R"(<Device Id="A" Type="VirtualCapture" EnableCapturingOnStart="TRUE"/>
         <Device Id="B" Type="VirtualCapture" BaseFilename="b.igs.mha"
                 EnableCapturingOnStart="false"/>
         <Device Id="C" Type="SavedDataSource" BaseFilename="ignored.igs.mha"/>)");
  ASSERT_EQ(devices.size(), 3u);
  ASSERT_TRUE(devices[0].capture && devices[1].capture);
  EXPECT_TRUE(devices[0].capture->enableCapturingOnStart);
  EXPECT_EQ(devices[0].capture->baseFilename, VirtualCaptureSettings{}.baseFilename);
  EXPECT_FALSE(devices[1].capture->enableCapturingOnStart);
  EXPECT_EQ(devices[1].capture->baseFilename, "b.igs.mha");
  EXPECT_FALSE(devices[2].capture.has_value());
}

TEST(DeviceList, NoDataCollectionIsNoDevices) {
  EXPECT_TRUE(
      ReadDeviceList(PlusConfiguration::Parse("<PlusConfiguration/>", "/data/set.xml")).empty());
}

TEST(DeviceList, MalformedDevicesNameFileLineElementAndAttribute) {
  EXPECT_EQ(ErrorOf(R"(<Device Type="VirtualCapture"/>)"),
            "/data/set.xml: line 3: <Device>: Id: expected a non-empty value, got none");
  EXPECT_EQ(ErrorOf(R"(<Device Id="A"/>)"),
            "/data/set.xml: line 3: <Device>: Type: expected a non-empty value, got none");
  EXPECT_EQ(ErrorOf("<Device Id=\"A\" Type=\"T\"/>\n<Device Id=\"A\" Type=\"U\"/>"),
            "/data/set.xml: line 4: <Device>: Id: expected an Id no other Device has, got A");
  EXPECT_EQ(ErrorOf("<Device Id=\"A\" Type=\"T\">\n<OutputChannels><OutputChannel/>"
                    "</OutputChannels></Device>"),
            "/data/set.xml: line 4: <OutputChannel>: Id: expected a non-empty value, got none");
  EXPECT_EQ(ErrorOf(R"(<Device Id="A" Type="VirtualCapture" EnableCapturingOnStart="yes"/>)"),
            "/data/set.xml: line 3: <Device>: EnableCapturingOnStart: expected TRUE or FALSE, "
            "got yes");
}

TEST(DeviceList, DefaultIsAReplayingPlusServer) {
  const std::vector<ListedDevice> devices = DefaultDeviceList();
  ASSERT_EQ(Ids(devices), (std::vector<std::string>{"TrackedVideoDevice", "CaptureDevice"}));
  EXPECT_EQ(devices[0].type, "SavedDataSource");
  EXPECT_EQ(devices[0].outputChannels, std::vector<std::string>{"TrackedVideoStream"});
  EXPECT_EQ(devices[1].type, "VirtualCapture");
  EXPECT_TRUE(devices[1].capture.has_value());
}

TEST(DeviceList, CaptureDeviceAddedOnlyWhenNoneIsThere) {
  const std::vector<ListedDevice> simulator =
      WithCaptureDevice(Parse(R"(<Device Id="CaptureDevice" Type="EMTrustSimulator"/>)"));
  EXPECT_EQ(Ids(simulator), (std::vector<std::string>{"CaptureDevice", "CaptureDevice2"}));
  EXPECT_TRUE(simulator[1].capture.has_value());
  const std::vector<ListedDevice> withCapture =
      WithCaptureDevice(Parse(R"(<Device Id="Mine" Type="VirtualCapture"/>)"));
  EXPECT_EQ(Ids(withCapture), std::vector<std::string>{"Mine"});
}

}  // namespace
}  // namespace emtrust
