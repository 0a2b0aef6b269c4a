// PLUS's remote-control commands as its clients send them (PlusLib's docs/PlusServerCommands.md:
// STRING "CMD_<uid>" with `<Command Name=".." .../>`, answered by STRING "ACK_<uid>" with
// `<CommandReply Status="SUCCESS|FAIL" Message=".."/>`; OpenIGTLink 3's COMMAND / RTS_COMMAND),
// parsed, dispatched and answered.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <map>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"
#include "IGTL/MessageCodec.h"
#include "IGTL/Remote/CaptureCommands.h"
#include "IGTL/Remote/CommandDispatcher.h"
#include "IGTL/Remote/IdCommands.h"
#include "IGTL/Remote/RemoteCommand.h"
#include "IGTL/Remote/TransformCommands.h"
#include "Support/HandBuiltIgtl.h"

namespace emtrust {
namespace {

// What a message built by hand decodes to, as the server's receive path sees it.
Message Received(const wire::Bytes& bytes) {
  const DecodeResult result = Decode(bytes);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().Describe());
  return result.ok() ? result.message() : Message(StringMessage{});
}

RemoteCommand CommandOf(const wire::Bytes& bytes) {
  const CommandParse parse = ParseRemoteCommand(Received(bytes));
  EXPECT_EQ(parse.kind, CommandParse::Kind::kCommand) << parse.error;
  return parse.command;
}

std::map<std::string, std::string> ReplyAttributes(const std::string& xml, std::string* root) {
  tinyxml2::XMLDocument document;
  EXPECT_EQ(document.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << xml;
  std::map<std::string, std::string> attributes;
  const tinyxml2::XMLElement* element = document.RootElement();
  if (!element) return attributes;
  *root = element->Name();
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
    attributes[a->Name()] = a->Value();
  }
  return attributes;
}

TEST(RemoteCommand, PlusStringCommandWithItsAttributes) {
  const RemoteCommand command = CommandOf(wire::PlusStringCommand(
      "42",
      "<Command Name=\"StartRecording\" CaptureDeviceId=\"CaptureDevice\" "
      "OutputFilename=\"PlusServerRecording.mha\" EnableCompression=\"False\"/>"));
  EXPECT_EQ(command.form, RemoteCommand::Form::kString);
  EXPECT_EQ(command.id, 42u);
  EXPECT_EQ(command.name, "StartRecording");
  ASSERT_TRUE(command.Attribute("OutputFilename"));
  EXPECT_EQ(*command.Attribute("OutputFilename"), "PlusServerRecording.mha");
  EXPECT_EQ(*command.Attribute("CaptureDeviceId"), "CaptureDevice");
  EXPECT_EQ(command.Attribute("Missing"), nullptr);
  // The element form PLUS's own client writes, with a closing tag.
  EXPECT_EQ(
      CommandOf(wire::PlusStringCommand("7", "<Command Name=\"RequestChannelIds\"></Command>"))
          .name,
      "RequestChannelIds");
}

TEST(RemoteCommand, Version2CommandTakesItsNameFromTheNameField) {
  const RemoteCommand command = CommandOf(
      wire::Version2Command("SlicerClient", 9, "RequestDeviceIds",
                            "<Command Name=\"RequestDeviceIds\" DeviceType=\"VirtualCapture\" />"));
  EXPECT_EQ(command.form, RemoteCommand::Form::kCommand);
  EXPECT_EQ(command.id, 9u);
  EXPECT_EQ(command.deviceName, "SlicerClient");
  EXPECT_EQ(command.name, "RequestDeviceIds");
  EXPECT_EQ(*command.Attribute("DeviceType"), "VirtualCapture");
}

TEST(RemoteCommand, MalformedOnesSayWhyAndOthersAreNotCommands) {
  const std::pair<wire::Bytes, const char*> malformed[] = {
      {wire::PlusStringCommand("abc", "<Command Name=\"X\"/>"), "decimal id"},
      {wire::PlusStringCommand("", "<Command Name=\"X\"/>"), "decimal id"},
      {wire::PlusStringCommand("99999999999", "<Command Name=\"X\"/>"), "decimal id"},
      {wire::PlusStringCommand("1", "<Command Name=\"X\""), "not XML"},
      {wire::PlusStringCommand("1", "<Reply Name=\"X\"/>"), "<Command>"},
      {wire::PlusStringCommand("1", "<Command/>"), "Name"},
      {wire::Version2Command("C", 1, "", "<Command/>"), "no command name"},
      {wire::Version2Command("C", 1, "X", "not xml"), "not XML"},
  };
  for (const auto& [bytes, why] : malformed) {
    const CommandParse parse = ParseRemoteCommand(Received(bytes));
    EXPECT_EQ(parse.kind, CommandParse::Kind::kMalformed) << why;
    EXPECT_NE(parse.error.find(why), std::string::npos) << parse.error;
  }
  EXPECT_EQ(ParseRemoteCommand(StringMessage{"ACK_1", 0.0, "<CommandReply/>"}).kind,
            CommandParse::Kind::kNotACommand);
  EXPECT_EQ(ParseRemoteCommand(StringMessage{"EMTrustStatus", 0.0, "{}"}).kind,
            CommandParse::Kind::kNotACommand);
  CommandMessage reply;
  reply.reply = true;
  EXPECT_EQ(ParseRemoteCommand(reply).kind, CommandParse::Kind::kNotACommand);
  EXPECT_EQ(ParseRemoteCommand(TransformMessage{}).kind, CommandParse::Kind::kNotACommand);
  // PLUS compares the prefix without regard to case.
  EXPECT_EQ(ParseRemoteCommand(StringMessage{"cmd_3", 0.0, "<Command Name=\"X\"/>"}).kind,
            CommandParse::Kind::kCommand);
}

TEST(RemoteCommand, StringReplyIsAckWithStatusAndEscapedMessage) {
  const RemoteCommand command =
      CommandOf(wire::PlusStringCommand("17", "<Command Name=\"RequestChannelIds\"/>"));
  const Message ok = ReplyMessage(command, CommandReply::Success("A,B \"quoted\" <&>"), 1.0);
  const auto& text = std::get<StringMessage>(ok);
  EXPECT_EQ(text.deviceName, "ACK_17");
  std::string root;
  auto attributes = ReplyAttributes(text.text, &root);
  EXPECT_EQ(root, "CommandReply");
  EXPECT_EQ(attributes["Status"], "SUCCESS");
  EXPECT_EQ(attributes["Message"], "A,B \"quoted\" <&>");
  EXPECT_EQ(attributes.count("Error"), 0u);
  EXPECT_EQ(std::get<StringMessage>(Decode(Encode(ok)).message()).text, text.text);

  const Message failed = ReplyMessage(command, CommandReply::Failure("no such device"), 1.0);
  attributes = ReplyAttributes(std::get<StringMessage>(failed).text, &root);
  EXPECT_EQ(attributes["Status"], "FAIL");
  EXPECT_EQ(attributes["Message"], "no such device");  // all a header-v1 client shows
  EXPECT_EQ(attributes["Error"], "no such device");
}

TEST(RemoteCommand, CommandReplyIsRtsCommandWithTheFieldsAsMetadata) {
  const RemoteCommand command =
      CommandOf(wire::Version2Command("SlicerClient", 9, "RequestDeviceIds", ""));
  const Message answer = ReplyMessage(
      command, CommandReply::Success("Capture,Tracker", {{"Capture", "Capture"}}), 2.0);
  const CommandMessage back = std::get<CommandMessage>(Decode(Encode(answer)).message());
  EXPECT_TRUE(back.reply);
  EXPECT_EQ(back.deviceName, "SlicerClient");
  EXPECT_EQ(back.commandId, 9u);
  EXPECT_EQ(back.commandName, "RequestDeviceIds");
  std::string root;
  auto attributes = ReplyAttributes(back.text, &root);
  EXPECT_EQ(root, "CommandReply");
  EXPECT_EQ(attributes["Name"], "RequestDeviceIds");
  EXPECT_EQ(attributes["Status"], "SUCCESS");
  EXPECT_EQ(attributes["Message"], "Capture,Tracker");
  EXPECT_EQ(*FindMetadata(back.metadata, "Capture"), "Capture");
  EXPECT_EQ(*FindMetadata(back.metadata, "Status"), "SUCCESS");
  EXPECT_EQ(*FindMetadata(back.metadata, "Message"), "Capture,Tracker");
  EXPECT_EQ(FindMetadata(back.metadata, "Error"), nullptr);

  const Message failed = ReplyMessage(command, CommandReply::Failure("why"), 2.0);
  const auto& failure = std::get<CommandMessage>(failed);
  EXPECT_EQ(*FindMetadata(failure.metadata, "Status"), "FAIL");
  EXPECT_EQ(*FindMetadata(failure.metadata, "Error"), "why");
  EXPECT_EQ(ReplyAttributes(failure.text, &root)["Error"], "why");
}

TEST(CommandDispatcher, NamesAsPlusComparesThemUnknownAndThrowingHandlersFail) {
  CommandDispatcher dispatcher;
  dispatcher.Add("RequestChannelIds",
                 [](const RemoteCommand&) { return CommandReply::Success("Stream"); });
  dispatcher.Add("Throwing", [](const RemoteCommand&) -> CommandReply {
    throw InputError("Throwing", "Attr", "a number", "text");
  });
  RemoteCommand command;
  command.name = "requestchannelIDs";
  EXPECT_TRUE(dispatcher.Dispatch(command).success);
  command.name = "Reconstruct";
  const CommandReply unknown = dispatcher.Dispatch(command);
  EXPECT_FALSE(unknown.success);
  EXPECT_NE(unknown.error.find("unknown command 'Reconstruct'"), std::string::npos);
  EXPECT_NE(unknown.error.find("RequestChannelIds"), std::string::npos);
  command.name = "Throwing";
  const CommandReply thrown = dispatcher.Dispatch(command);
  EXPECT_FALSE(thrown.success);
  EXPECT_NE(thrown.error.find("Attr"), std::string::npos) << thrown.error;
  // The command's name once, though both the handler's error and the dispatcher name it.
  EXPECT_EQ(thrown.error.rfind("Throwing: ", 0), 0u) << thrown.error;
  EXPECT_EQ(thrown.error.find("Throwing: Throwing"), std::string::npos) << thrown.error;
}

TEST(IdCommands, ChannelsDevicesAndDevicesOfAType) {
  CommandDispatcher dispatcher;
  AddIdCommands(&dispatcher, {{"TrackedVideoDevice", "SavedDataSource", {"TrackedVideoStream"}},
                              {"CaptureDevice", "VirtualCapture", {}},
                              {"Second", "VirtualCapture", {"A", "B"}}});
  RemoteCommand command;
  command.name = "RequestChannelIds";
  const CommandReply channels = dispatcher.Dispatch(command);
  EXPECT_EQ(channels.message, "TrackedVideoStream,A,B");
  EXPECT_EQ(channels.parameters.size(), 3u);
  command.name = "RequestDeviceIds";
  EXPECT_EQ(dispatcher.Dispatch(command).message, "TrackedVideoDevice,CaptureDevice,Second");
  command.attributes = {{"DeviceType", "virtualcapture"}};
  EXPECT_EQ(dispatcher.Dispatch(command).message, "CaptureDevice,Second");
  command.attributes = {{"DeviceType", "VirtualVolumeReconstructor"}};
  const CommandReply none = dispatcher.Dispatch(command);
  EXPECT_TRUE(none.success);
  EXPECT_EQ(none.message, "");
}

CoordinateDefinition ImageToProbe() {
  CoordinateDefinition d;
  d.from = "Image";
  d.to = "Probe";
  d.matrix << 0, 0.08, 0, 11, -0.08, 0, 0, 50, 0, 0, 0.08, 0, 0, 0, 0, 1;
  d.error = 0.58;
  d.date = "012712_152030";
  return d;
}

RemoteCommand Named(std::string name, std::vector<std::pair<std::string, std::string>> attrs) {
  RemoteCommand command;
  command.name = std::move(name);
  command.attributes = std::move(attrs);
  return command;
}

TEST(TransformCommands, GetGivesTheDefinitionOrItsInverseAndPlusWording) {
  CommandDispatcher dispatcher;
  AddTransformCommands(&dispatcher, std::make_shared<TransformRepository>(
                                        std::vector<CoordinateDefinition>{ImageToProbe()},
                                        std::vector<std::string>{"ProbeToTracker"}));
  const CommandReply got =
      dispatcher.Dispatch(Named("GetTransform", {{"TransformName", "ImageToProbe"}}));
  ASSERT_TRUE(got.success) << got.error;
  EXPECT_NE(got.message.find("value=\"0 0.08 0 11 -0.08 0 0 50 0 0 0.08 0 0 0 0 1\""),
            std::string::npos)
      << got.message;
  EXPECT_EQ(*FindMetadata(got.parameters, "date"), "012712_152030");
  EXPECT_EQ(*FindMetadata(got.parameters, "error"), "0.58");
  const CommandReply inverse =
      dispatcher.Dispatch(Named("GetTransform", {{"TransformName", "ProbeToImage"}}));
  ASSERT_TRUE(inverse.success);
  Eigen::Matrix4d back;
  ASSERT_TRUE(ParseMatrix16(*FindMetadata(inverse.parameters, "ProbeToImage"), &back));
  EXPECT_TRUE((back * ImageToProbe().matrix).isIdentity(1e-9));
  EXPECT_FALSE(
      dispatcher.Dispatch(Named("GetTransform", {{"TransformName", "StylusToTracker"}})).success);
  EXPECT_FALSE(dispatcher.Dispatch(Named("GetTransform", {})).success);
}

TEST(TransformCommands, UpdateReplacesAddsAndRefusesWhatCannotBeServed) {
  std::vector<std::vector<CoordinateDefinition>> told;
  auto repository = std::make_shared<TransformRepository>(
      std::vector<CoordinateDefinition>{ImageToProbe()}, std::vector<std::string>{"ProbeToTracker"},
      [&](const std::vector<CoordinateDefinition>& all) {
        if (all.size() > 2) throw InputError("device set", "", "at most two", "three");
        told.push_back(all);
      });
  CommandDispatcher dispatcher;
  AddTransformCommands(&dispatcher, repository);
  // Written the other way round: replaces ImageToProbe rather than adding a second one.
  const CommandReply replaced = dispatcher.Dispatch(
      Named("UpdateTransform", {{"TransformName", "ProbeToImage"},
                                {"TransformValue", "12.5 0 0 0  0 12.5 0 0  0 0 12.5 0  0 0 0 1"},
                                {"TransformPersistent", "FALSE"},
                                {"TransformError", "0.2"}}));
  ASSERT_TRUE(replaced.success) << replaced.error;
  ASSERT_EQ(told.size(), 1u);
  EXPECT_EQ(told[0].size(), 1u);
  EXPECT_NEAR(repository->Get("ImageToProbe")->definition.matrix(0, 0), 0.08, 1e-12);
  EXPECT_FALSE(repository->Get("ProbeToImage")->persistent);
  const CommandReply added = dispatcher.Dispatch(
      Named("UpdateTransform", {{"TransformName", "StylusTipToStylus"},
                                {"TransformValue", "1 0 0 200 0 1 0 0 0 0 1 0 0 0 0 1"}}));
  EXPECT_TRUE(added.success);
  EXPECT_TRUE(repository->Get("StylusTipToStylus"));
  const std::vector<std::vector<std::pair<std::string, std::string>>> refused = {
      {{"TransformName", "ProbeToTracker"}, {"TransformValue", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"}},
      {{"TransformName", "AToB"}, {"TransformValue", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"}},
      {{"TransformName", "CToD"}, {"TransformValue", "1 1 0 0 0 1 0 0 0 0 1 0 0 0 0 1"}},
      {{"TransformName", "CToD"}, {"TransformValue", "1 0 0 0 0 1 0 0 0 0 -1 0 0 0 0 1"}},
      {{"TransformName", "CToD"}, {"TransformValue", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1"}},
      {{"TransformName", "CToD"}, {"TransformValue", "1 2 3"}},
      {{"TransformName", "Nothing"}, {"TransformValue", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"}},
      {{"TransformName", "CToD"},
       {"TransformValue", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"},
       {"TransformError", "-1"}},
  };
  for (const auto& attributes : refused) {
    const CommandReply reply = dispatcher.Dispatch(Named("UpdateTransform", attributes));
    EXPECT_FALSE(reply.success) << attributes[0].second << " " << attributes[1].second;
  }
  EXPECT_FALSE(repository->Get("AToB"));  // refused by `changed`: not kept
  EXPECT_EQ(told.size(), 2u);
}

// StartRecording and StopRecording's own rules, with a capture whose start and stop only note
// what they were asked (the recording itself is tested where it runs: SessionCommandsTest,
// RemoteControlCliTest).
struct NotedCapture {
  bool recording = false;
  std::string path;
  CaptureControl Control() {
    CaptureControl control;
    control.deviceId = "CaptureDevice";
    control.baseFilename = "Recording.igs.mhd";  // as PLUS's Ultrasonix device set names it
    control.recording = [this] { return recording; };
    control.start = [this](const std::string& p) { recording = true, path = p; };
    control.stop = [this] {
      recording = false;
      return std::vector<RecordedFile>{{path, 12}, {"x_Image.igs.mha", 10}};
    };
    return control;
  }
};

RemoteCommand Command(const std::string& name,
                      std::vector<std::pair<std::string, std::string>> attributes) {
  RemoteCommand command;
  command.name = name;
  command.attributes = std::move(attributes);
  return command;
}

TEST(CaptureCommands, StartStopAndTheirRefusalsAsPlusServerGivesThem) {
  NotedCapture capture;
  CommandDispatcher dispatcher;
  AddCaptureCommands(&dispatcher, {capture.Control()});
  EXPECT_FALSE(dispatcher.Dispatch(Command("StopRecording", {})).success);
  EXPECT_FALSE(
      dispatcher.Dispatch(Command("StartRecording", {{"OutputFilename", "a.nrrd"}})).success);
  EXPECT_FALSE(
      dispatcher.Dispatch(Command("StartRecording", {{"CaptureDeviceId", "Other"}})).success);
  // Without a file name: the base name stamped; PLUS's detached .mhd recorded as .mha.
  const CommandReply started = dispatcher.Dispatch(Command("StartRecording", {}));
  ASSERT_TRUE(started.success) << started.error;
  EXPECT_EQ(capture.path.rfind("Recording_", 0), 0u) << capture.path;
  EXPECT_EQ(capture.path.substr(capture.path.size() - 8), ".igs.mha") << capture.path;
  EXPECT_NE(started.message.find("as .mha"), std::string::npos) << started.message;
  EXPECT_FALSE(dispatcher.Dispatch(Command("StartRecording", {})).success) << "already recording";
  const CommandReply stopped = dispatcher.Dispatch(Command("StopRecording", {}));
  ASSERT_TRUE(stopped.success);
  EXPECT_NE(stopped.message.find("12 frames to " + capture.path + "; 10 frames to x_Image.igs.mha"),
            std::string::npos)
      << stopped.message;
  EXPECT_EQ(*FindMetadata(stopped.parameters, "NumberOfFrames1"), "10");
  // Plus Remote takes the file after the message's last '/': the recording's own.
  EXPECT_EQ(stopped.message.substr(stopped.message.size() - capture.path.size()), capture.path)
      << stopped.message;
}

TEST(CaptureCommands, StampedNamesKeepTheirExtension) {
  const double when_s = 1700000000.0;
  const std::string stamped = StampedFilename("Rec.igs.mha", when_s);
  EXPECT_EQ(stamped.size(), std::string("Rec_YYYYMMDD_HHMMSS.igs.mha").size()) << stamped;
  EXPECT_EQ(stamped.substr(stamped.size() - 8), ".igs.mha");
  EXPECT_EQ(StampedFilename("Rec.igs.mhd", when_s).substr(stamped.size() - 8), ".igs.mhd");
  EXPECT_EQ(StampedFilename("Rec", when_s).rfind("Rec_", 0), 0u);
}

}  // namespace
}  // namespace emtrust
