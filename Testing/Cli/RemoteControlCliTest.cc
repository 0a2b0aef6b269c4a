// `emtrust devices` driven by PLUS's remote control as Slicer's Plus Remote and
// PlusServerRemoteControl drive a PlusServer: the real binary on port 0, commands built by hand
// (header-v1 STRING CMD_<id>, header-v2 COMMAND) sent over loopback, every wait bounded.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "ChildProcess.h"
#include "DeviceTestData.h"
#include "IGTL/MessageCodec.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/HandBuiltIgtl.h"
#include "Support/PlusData.h"
#include "Support/RawIgtlPeer.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
constexpr milliseconds kWait{15000};  // generous bound; never a timing assertion

constexpr const char* kNwireSet = "PlusDeviceSet_Server_Sim_NwirePhantom.xml";

// A reply as a header-v1 client reads it: Status and Message of `<CommandReply>`.
struct StringReply {
  bool success = false;
  std::string message;
  std::string text;
};

std::string AttributeOf(const std::string& xml, const std::string& name) {
  std::smatch match;
  if (!std::regex_search(xml, match, std::regex(" " + name + "=\"([^\"]*)\""))) return "";
  return match[1];
}

class RemoteControlCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_remote_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    // The server's working folder, where relative recordings go.
    previous_ = fs::current_path();
    fs::current_path(folder_);
  }
  void TearDown() override {
    process_.reset();
    fs::current_path(previous_);
    fs::remove_all(folder_);
  }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

  // Starts `emtrust devices` and connects `peer_`; false (with a failure) when either fails.
  bool Serve(const std::vector<std::string>& arguments) {
    std::vector<std::string> words = {"devices", "--port", "0"};
    words.insert(words.end(), arguments.begin(), arguments.end());
    process_ = std::make_unique<testing::ChildProcess>(words, folder_ / "stderr.txt", kWait);
    const std::uint16_t port = process_->Port();
    EXPECT_NE(port, 0) << Errors();
    if (port == 0) return false;
    peer_ = std::make_unique<RawIgtlPeer>(RawIgtlPeer::Connect(port));
    EXPECT_TRUE(peer_->valid());
    return peer_->valid();
  }
  std::string Errors() const { return process_->Errors(); }

  // PLUS 2.9's form; the reply's Status and Message (a failure when none comes).
  StringReply Send(const std::string& xml) {
    const std::string id = std::to_string(++nextId_);
    EXPECT_TRUE(peer_->Send(wire::PlusStringCommand(id, xml)));
    const std::optional<Bytes> ack =
        peer_->NextMatching([&](const Message& m) { return DeviceName(m) == "ACK_" + id; }, kWait);
    if (!ack) {
      ADD_FAILURE() << "no ACK_" << id << " for " << xml << "\n" << Errors();
      return {};
    }
    EXPECT_EQ((*ack)[1], 1) << "header v1, as the command came";
    const std::string text = std::get<StringMessage>(Decode(*ack).message()).text;
    return {AttributeOf(text, "Status") == "SUCCESS", AttributeOf(text, "Message"), text};
  }
  // OpenIGTLink 3's form; the RTS_COMMAND (empty when none comes).
  CommandMessage SendVersion2(const std::string& name, const std::string& xml) {
    const std::uint32_t id = ++nextId_;
    EXPECT_TRUE(peer_->Send(wire::Version2Command("Slicer", id, name, xml)));
    const std::optional<Bytes> answer = peer_->NextMatching(
        [&](const Message& m) {
          const auto* reply = std::get_if<CommandMessage>(&m);
          return reply && reply->reply && reply->commandId == id;
        },
        kWait);
    if (!answer) {
      ADD_FAILURE() << "no RTS_COMMAND " << id << " for " << xml << "\n" << Errors();
      return {};
    }
    EXPECT_EQ((*answer)[1], 2);
    return std::get<CommandMessage>(Decode(*answer).message());
  }
  // The next IMAGE of `device` the server sends.
  std::optional<ImageMessage> NextImage(const std::string& device) {
    const std::optional<Bytes> bytes =
        peer_->NextMatching([&](const Message& m) { return DeviceName(m) == device; }, kWait);
    if (!bytes) return std::nullopt;
    return std::get<ImageMessage>(Decode(*bytes).message());
  }

  fs::path folder_;
  fs::path previous_;
  std::unique_ptr<testing::ChildProcess> process_;
  std::unique_ptr<RawIgtlPeer> peer_;
  std::uint32_t nextId_ = 0;
};

std::string Metadata(const CommandMessage& reply, const std::string& key) {
  const std::string* value = FindMetadata(reply.metadata, key);
  return value ? *value : "(no " + key + ")";
}

std::vector<double> Numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> numbers;
  for (double x = 0; in >> x;) numbers.push_back(x);
  return numbers;
}

TEST_F(RemoteControlCli, ListsPlusNwirePhantomDevicesAndChannels) {
  EMTRUST_REQUIRE_PLUS_DATA(set, kNwireSet);
  ASSERT_TRUE(Serve({"--config", set}));
  const StringReply all = Send("<Command Name=\"RequestDeviceIds\"></Command>");
  EXPECT_TRUE(all.success) << all.text;
  EXPECT_EQ(all.message, "TrackedVideoDevice,CaptureDevice,VolumeReconstructorDevice");
  const StringReply captures =
      Send("<Command Name=\"RequestDeviceIds\" DeviceType=\"VirtualCapture\"></Command>");
  EXPECT_EQ(captures.message, "CaptureDevice") << captures.text;
  const CommandMessage channels =
      SendVersion2("RequestChannelIds", "<Command Name=\"RequestChannelIds\"/>");
  EXPECT_EQ(Metadata(channels, "Status"), "SUCCESS");
  EXPECT_EQ(Metadata(channels, "TrackedVideoStream"), "TrackedVideoStream");
  EXPECT_NE(Errors().find("emtrust devices: command RequestDeviceIds 1 from client "),
            std::string::npos)
      << Errors();
}

TEST_F(RemoteControlCli, RecordsWhatItSendsAndSaysHowManyFramesWentWhere) {
  EMTRUST_REQUIRE_PLUS_DATA(set, kNwireSet);
  ASSERT_TRUE(Serve({"--config", set}));
  const StringReply started = Send(
      "<Command Name=\"StartRecording\" CaptureDeviceId=\"CaptureDevice\" "
      "OutputFilename=\"capture.igs.mha\"/>");
  ASSERT_TRUE(started.success) << started.text;
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(NextImage("Image_Reference")) << Errors();
  const CommandMessage stopped = SendVersion2(
      "StopRecording", "<Command Name=\"StopRecording\" CaptureDeviceId=\"CaptureDevice\"/>");
  ASSERT_EQ(Metadata(stopped, "Status"), "SUCCESS") << stopped.text;
  // Relative to the server's working folder: tracking in the file named, images beside it.
  EXPECT_EQ(Metadata(stopped, "OutputFilename"), "capture.igs.mha");
  EXPECT_EQ(Metadata(stopped, "OutputFilename1"), "capture_Image_Reference.igs.mha");
  const Sequence tracking = ReadSequence(File("capture.igs.mha"));
  const Sequence images = ReadSequence(File("capture_Image_Reference.igs.mha"));
  EXPECT_EQ(std::to_string(tracking.frameCount()), Metadata(stopped, "NumberOfFrames"));
  EXPECT_EQ(std::to_string(images.frameCount()), Metadata(stopped, "NumberOfFrames1"));
  EXPECT_GE(images.frameCount(), 4u);  // at least the images received while recording, less one
  EXPECT_EQ(images.geometry().width, 820u);
  EXPECT_EQ(tracking.TransformNames(),  // in the recorder's order
            (std::vector<std::string>{"ProbeToReference", "ProbeToTracker", "ReferenceToTracker"}));
  // A second stop: nothing is recording.
  EXPECT_FALSE(Send("<Command Name=\"StopRecording\"/>").success);
}

TEST_F(RemoteControlCli, RecordsToTheStampedBaseFilenameAndFromStartUpWhenEnabled) {
  EMTRUST_REQUIRE_PLUS_DATA(set, kNwireSet);
  std::ifstream in(set);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string replay = "SequenceFile=\"fCal_Test_Calibration_3NWires.igs.mha\"";
  ASSERT_NE(text.find(replay), std::string::npos);
  text.replace(
      text.find(replay), replay.size(),
      "SequenceFile=\"" +
          (fs::path(set).parent_path() / "fCal_Test_Calibration_3NWires.igs.mha").string() + "\"");
  const std::string off = "EnableCapturingOnStart=\"FALSE\"";
  text.replace(text.find(off), off.size(), "EnableCapturingOnStart=\"TRUE\"");
  std::ofstream(File("set.xml")) << text;
  ASSERT_TRUE(Serve({"--config", File("set.xml")}));
  ASSERT_TRUE(NextImage("Image_Reference"));
  const StringReply stopped = Send("<Command Name=\"StopRecording\"/>");
  ASSERT_TRUE(stopped.success) << stopped.text << Errors();
  const std::regex recorded(
      "recorded ([0-9]+) frames to (RecordingTest_[0-9]{8}_[0-9]{6}.igs.mha)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(stopped.message, match, recorded)) << stopped.message;
  EXPECT_EQ(std::to_string(ReadSequence(File(match[2])).frameCount()), match[1].str());
  EXPECT_NE(Errors().find("CaptureDevice recording to RecordingTest_"), std::string::npos)
      << Errors();
}

TEST_F(RemoteControlCli, GetsAndUpdatesCoordinateDefinitionsAndServesTheUpdate) {
  EMTRUST_REQUIRE_PLUS_DATA(set, kNwireSet);
  ASSERT_TRUE(Serve({"--config", set}));
  const CommandMessage got = SendVersion2(
      "GetTransform", "<Command Name=\"GetTransform\" TransformName=\"ImageToProbe\"/>");
  ASSERT_EQ(Metadata(got, "Status"), "SUCCESS") << got.text;
  const std::vector<double> expected = {0, 0.08, 0, 11, -0.08, 0, 0, 50, 0, 0, 0.08, 0, 0, 0, 0, 1};
  EXPECT_EQ(Numbers(Metadata(got, "ImageToProbe")), expected);
  const std::optional<ImageMessage> before = NextImage("Image_Reference");
  ASSERT_TRUE(before);
  EXPECT_NEAR(before->spacing_mm.x(), 0.08, 1e-6);

  const StringReply updated = Send(
      "<Command Name=\"UpdateTransform\" TransformName=\"ImageToProbe\" "
      "TransformValue=\"0 0.1 0 11 -0.1 0 0 50 0 0 0.1 0 0 0 0 1\"/>");
  ASSERT_TRUE(updated.success) << updated.text;
  // Messages already queued keep the old calibration; the next samples carry the new one.
  bool changed = false;
  for (int k = 0; k < 50 && !changed; ++k) {
    const std::optional<ImageMessage> image = NextImage("Image_Reference");
    ASSERT_TRUE(image) << Errors();
    changed = std::abs(image->spacing_mm.x() - 0.1) < 1e-6;
  }
  EXPECT_TRUE(changed);
  const StringReply reread =
      Send("<Command Name=\"GetTransform\" TransformName=\"ProbeToImage\"/>");
  EXPECT_TRUE(reread.success) << reread.text;

  const StringReply measured = Send(
      "<Command Name=\"UpdateTransform\" TransformName=\"ProbeToTracker\" "
      "TransformValue=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/>");
  EXPECT_FALSE(measured.success);
  EXPECT_NE(measured.message.find("measure"), std::string::npos) << measured.text;
  // ProbeToReference is served, computed through the measured ones: a definition would loop.
  const StringReply computed = Send(
      "<Command Name=\"UpdateTransform\" TransformName=\"ProbeToReference\" "
      "TransformValue=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/>");
  EXPECT_FALSE(computed.success);
  EXPECT_NE(computed.message.find("already computed as ProbeToReference = "), std::string::npos)
      << computed.text;
}

TEST_F(RemoteControlCli, UnknownCommandsAndDevicesFailMalformedOnesAreLoggedAndSkipped) {
  EMTRUST_REQUIRE_PLUS_DATA(set, kNwireSet);
  ASSERT_TRUE(Serve({"--config", set}));
  EXPECT_FALSE(Send("<Command Name=\"ReconstructVolume\"/>").success);
  const StringReply unknown =
      Send("<Command Name=\"StartRecording\" CaptureDeviceId=\"NoSuchDevice\"/>");
  EXPECT_FALSE(unknown.success);
  EXPECT_NE(unknown.message.find("NoSuchDevice"), std::string::npos) << unknown.text;
  EXPECT_FALSE(Send("<Command Name=\"GetTransform\" TransformName=\"NoneToNowhere\"/>").success);
  ASSERT_TRUE(peer_->Send(wire::PlusStringCommand("99", "<Command Name=")));
  EXPECT_TRUE(Send("<Command Name=\"RequestChannelIds\"/>").success);  // still answering
  const std::string errors = Errors();
  EXPECT_NE(errors.find("emtrust devices: malformed command from client "), std::string::npos)
      << errors;
  EXPECT_TRUE(std::regex_search(
      errors, std::regex("emtrust devices: command ReconstructVolume 1 from client [0-9]+: FAIL")))
      << errors;
}

TEST_F(RemoteControlCli, ReplayAloneListsAReplayingPlusServerAndRecords) {
  WriteSequence(File("small.igs.mha"), testing::SmallRecording(5));
  ASSERT_TRUE(Serve({"--replay", File("small.igs.mha"), "--repeat"}));
  EXPECT_EQ(Send("<Command Name=\"RequestDeviceIds\"/>").message,
            "TrackedVideoDevice,CaptureDevice");
  EXPECT_EQ(Send("<Command Name=\"RequestChannelIds\"/>").message, "TrackedVideoStream");
  ASSERT_TRUE(Send("<Command Name=\"StartRecording\" OutputFilename=\"r.igs.mha\"/>").success);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(NextImage("Image"));
  const StringReply stopped = Send("<Command Name=\"StopRecording\"/>");
  ASSERT_TRUE(stopped.success) << stopped.text;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(stopped.message, match,
                                std::regex("recorded ([0-9]+) frames to r.igs.mha; ([0-9]+) "
                                           "frames to r_Image.igs.mha")))
      << stopped.message;
  EXPECT_EQ(std::to_string(ReadSequence(File("r.igs.mha")).frameCount()), match[1].str());
  EXPECT_EQ(std::to_string(ReadSequence(File("r_Image.igs.mha")).frameCount()), match[2].str());
}

TEST_F(RemoteControlCli, StoppingTheServerFinishesARecordingUnderWay) {
  WriteSequence(File("small.igs.mha"), testing::SmallRecording(5));
  ASSERT_TRUE(Serve({"--replay", File("small.igs.mha"), "--repeat"}));
  ASSERT_TRUE(Send("<Command Name=\"StartRecording\" OutputFilename=\"late.igs.mha\"/>").success);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(NextImage("Image"));
  ASSERT_TRUE(process_->Signal(SIGTERM));
  EXPECT_EQ(process_->Wait(), 0) << Errors();
  std::smatch match;
  const std::string errors = Errors();
  ASSERT_TRUE(std::regex_search(
      errors, match, std::regex("CaptureDevice recorded ([0-9]+) frames to late_Image.igs.mha")))
      << errors;
  EXPECT_EQ(std::to_string(ReadSequence(File("late_Image.igs.mha")).frameCount()), match[1].str());
  EXPECT_GE(ReadSequence(File("late.igs.mha")).frameCount(), 2u);
}

TEST_F(RemoteControlCli, SimulatorListsItsDeviceAndACaptureDevice) {
  ASSERT_TRUE(Serve({"--config", EMTRUST_SIMULATOR_CONFIG}));
  EXPECT_EQ(Send("<Command Name=\"RequestDeviceIds\"/>").message, "EMTrustSimulator,CaptureDevice");
  EXPECT_EQ(Send("<Command Name=\"RequestChannelIds\"/>").message, "EMTrustStream");
}

}  // namespace
}  // namespace emtrust
