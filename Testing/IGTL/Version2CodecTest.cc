// Header version 2 (OpenIGTLink 3, Slicer's OpenIGTLinkIF) and COMMAND / RTS_COMMAND, against
// messages laid out by hand from the protocol's description (Support/HandBuiltIgtl).
#include <gtest/gtest.h>
#include <igtl_util.h>

#include <algorithm>

#include "Core/Geometry/InputError.h"
#include "IGTL/MessageCodec.h"
#include "IGTL/MessageFramer.h"
#include "Support/HandBuiltIgtl.h"

namespace emtrust {
namespace {

using wire::MetaPair;

Eigen::Matrix4d SamplePose() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  m.topRightCorner<3, 1>() << 12.5, -40.25, 310.0;
  return m;
}

Bytes TransformV2(const std::vector<MetaPair>& metadata, std::size_t extraExtended = 0) {
  return wire::Message(
      2, "TRANSFORM", "ProbeToTracker", 1000.5,
      wire::Version2Body(wire::TransformContent(SamplePose()), metadata, 7, extraExtended));
}

DecodeResult Decoded(const Bytes& bytes) { return Decode(bytes); }

template <class T>
T As(const DecodeResult& result) {
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().Describe());
  return result.ok() ? std::get<T>(result.message()) : T{};
}

DecodeError ErrorOf(const Bytes& bytes) {
  const DecodeResult result = Decode(bytes);
  EXPECT_FALSE(result.ok());
  return result.ok() ? DecodeError{} : result.error();
}

// Rewrites the CRC of a message whose body was edited, so that the edit reaches the layout checks.
Bytes WithCrc(const Bytes& message) {
  Bytes body(message.begin() + kIgtlHeaderSize, message.end());
  Bytes crc;
  wire::Put64(crc64(body.data(), body.size(), crc64(nullptr, 0, 0ULL)), &crc);
  Bytes out = message;
  std::copy(crc.begin(), crc.end(), out.begin() + 50);
  return out;
}

TEST(Version2Codec, TransformKeepsItsPoseItsMetadataInOrderAndItsTimestamp) {
  const TransformMessage decoded = As<TransformMessage>(Decoded(TransformV2(
      {{"TransformStatus", "OK"}, {"MRMLNodeName", "Probe\xc3\xa9", 106}, {"Empty", ""}})));
  EXPECT_EQ(decoded.deviceName, "ProbeToTracker");
  EXPECT_NEAR(decoded.timestamp_s, 1000.5, 1e-6);
  EXPECT_TRUE(decoded.transform.matrix().isApprox(SamplePose(), 1e-6))
      << decoded.transform.matrix();
  const Metadata expected = {
      {"TransformStatus", "OK"}, {"MRMLNodeName", "Probe\xc3\xa9"}, {"Empty", ""}};
  EXPECT_EQ(decoded.metadata, expected);
}

TEST(Version2Codec, ExtendedHeaderFieldsANewerSenderAddsAreSkippedNotReadAsContent) {
  const TransformMessage decoded =
      As<TransformMessage>(Decoded(TransformV2({{"TransformStatus", "OK"}}, 8)));
  EXPECT_TRUE(decoded.transform.matrix().isApprox(SamplePose(), 1e-6));
  EXPECT_EQ(decoded.metadata.size(), 1u);
}

TEST(Version2Codec, NoMetadataWithOrWithoutTheIndexCount) {
  EXPECT_TRUE(As<TransformMessage>(Decoded(TransformV2({}))).metadata.empty());
  Bytes body;  // extended header saying no metadata header at all
  wire::Put16(12, &body);
  wire::Put16(0, &body);
  wire::Put32(0, &body);
  wire::Put32(0, &body);
  const Bytes content = wire::TransformContent(SamplePose());
  body.insert(body.end(), content.begin(), content.end());
  const TransformMessage bare =
      As<TransformMessage>(Decoded(wire::Message(2, "TRANSFORM", "ProbeToTracker", 1.0, body)));
  EXPECT_TRUE(bare.transform.matrix().isApprox(SamplePose(), 1e-6));
  EXPECT_TRUE(bare.metadata.empty());
}

TEST(Version2Codec, StringStatusAndImageContentsComeOutWhole) {
  const StringMessage text = As<StringMessage>(Decoded(
      wire::Message(2, "STRING", "EMTrustStatus", 5.0,
                    wire::Version2Body(wire::StringContent("hello"), {{"Source", "Slicer"}}))));
  EXPECT_EQ(text.text, "hello");
  EXPECT_EQ(text.metadata, (Metadata{{"Source", "Slicer"}}));

  const StatusMessage status = As<StatusMessage>(Decoded(
      wire::Message(2, "STATUS", "Tracker", 5.0,
                    wire::Version2Body(wire::StatusContent(1, "", "fine"), {{"Key", "Value"}}))));
  EXPECT_EQ(status.statusText, "fine");
  EXPECT_EQ(status.metadata, (Metadata{{"Key", "Value"}}));

  const std::vector<std::uint8_t> pixels = {1, 2, 3, 4, 5, 6};
  const ImageMessage image = As<ImageMessage>(Decoded(wire::Message(
      2, "IMAGE", "Image_Reference", 5.0,
      wire::Version2Body(wire::ImageContent(3, 2, 0.5f, pixels), {{"Probe", "L14-5"}}))));
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.pixels, pixels);
  EXPECT_NEAR(image.spacing_mm.x(), 0.5, 1e-7);
  EXPECT_NEAR(image.imageToReference.translation().norm(), 0.0, 1e-6);  // first pixel at origin
  EXPECT_EQ(image.metadata, (Metadata{{"Probe", "L14-5"}}));
}

TEST(Version2Codec, TheCrcCoversTheWholeBodyMetadataIncluded) {
  Bytes flipped = TransformV2({{"TransformStatus", "OK"}});
  flipped.back() ^= 0x01;  // last byte of the metadata value
  EXPECT_EQ(ErrorOf(flipped).kind, DecodeErrorKind::kCrcMismatch);

  // A CRC over the content alone, as a receiver that ignores the extended header would compute.
  const Bytes content = wire::TransformContent(SamplePose());
  Bytes contentOnly = TransformV2({});
  const Bytes reference = wire::Message(1, "TRANSFORM", "ProbeToTracker", 1000.5, content);
  std::copy(reference.begin() + 50, reference.begin() + 58, contentOnly.begin() + 50);
  EXPECT_EQ(ErrorOf(contentOnly).kind, DecodeErrorKind::kCrcMismatch);
}

TEST(Version2Codec, InconsistentSizesAreSkippableErrorsNamingTheField) {
  struct Case {
    const char* what;
    std::size_t offset;  // in the body
    std::vector<std::uint8_t> bytes;
    const char* field;
  };
  const Case cases[] = {
      {"extended header under 12 bytes", 0, {0x00, 0x0b}, "extended header size"},
      {"extended header past the body", 0, {0x7f, 0xff}, "extended header size"},
      {"metadata header past the body", 2, {0x7f, 0xff}, "metadata sizes"},
      {"metadata past the body", 4, {0x00, 0x10, 0x00, 0x00}, "metadata sizes"},
      {"pair count not matching the header size", 60, {0x00, 0x02}, "metadata header size"},
  };
  for (const Case& c : cases) {
    Bytes message = TransformV2({{"TransformStatus", "OK"}});
    std::copy(c.bytes.begin(), c.bytes.end(),
              message.begin() + static_cast<long>(kIgtlHeaderSize + c.offset));
    const DecodeError error = ErrorOf(WithCrc(message));
    EXPECT_EQ(error.kind, DecodeErrorKind::kBadContent) << c.what;
    EXPECT_EQ(error.field, c.field) << c.what << ": " << error.Describe();
    EXPECT_TRUE(error.Skippable()) << c.what;
  }
}

TEST(Version2Codec, KeysOtherEncodingsAndBadTextAreRefused) {
  EXPECT_NE(ErrorOf(TransformV2({{"Key", "v\xff", 106}})).Describe().find("UTF-8"),
            std::string::npos);
  EXPECT_NE(ErrorOf(TransformV2({{"Key", "wide", 1015}})).Describe().find("encoding"),
            std::string::npos);
  EXPECT_NE(ErrorOf(TransformV2({{"", "value"}})).Describe().find("key"), std::string::npos);
  EXPECT_NE(ErrorOf(TransformV2({{"Bad\nKey", "value"}})).Describe().find("key"),
            std::string::npos);
}

TEST(Version2Codec, AMalformedMessageIsCutAndTheNextOneDecoded) {
  Bytes bad = TransformV2({{"TransformStatus", "OK"}});
  bad[kIgtlHeaderSize + 4] = 0x10;  // metadata size past the body
  Bytes stream = WithCrc(bad);
  const Bytes good = TransformV2({{"TransformStatus", "OK"}});
  stream.insert(stream.end(), good.begin(), good.end());
  MessageFramer framer;
  framer.Append(stream.data(), stream.size());
  const auto first = framer.Next();
  ASSERT_TRUE(first && !first->ok());
  const auto second = framer.Next();
  ASSERT_TRUE(second && second->ok());
  EXPECT_FALSE(framer.Broken());
}

TEST(Version2Codec, HeaderVersion3IsNotGuessedAt) {
  Bytes message = TransformV2({});
  message[1] = 3;
  EXPECT_EQ(ErrorOf(message).kind, DecodeErrorKind::kUnsupportedVersion);
}

TEST(Version2Codec, MetadataGoesOutAsHeaderVersion2AndComesBack) {
  TransformMessage pose;
  pose.deviceName = "ProbeToTracker";
  pose.transform = Rigid3(SamplePose());
  pose.timestamp_s = 42.25;
  const Bytes plain = Encode(pose);
  EXPECT_EQ(plain[1], 1);  // no metadata: header v1, as PlusServer sends
  pose.metadata = {{"TransformStatus", "OK"}, {"Note", "\xc3\xa9t\xc3\xa9"}};
  const Bytes tagged = Encode(pose);
  ASSERT_EQ(tagged[1], 2);
  // Extended header: 12 bytes, metadata header 2 + 2 * 8, metadata 15 + 2 + 4 + 5 bytes.
  EXPECT_EQ(wire::Bytes(tagged.begin() + 58, tagged.begin() + 66),
            (wire::Bytes{0, 12, 0, 18, 0, 0, 0, 26}));
  // The value encodings: US-ASCII for "OK", UTF-8 for the accented one.
  const std::size_t metadataHeader = 58 + 12 + 48 + 2;
  EXPECT_EQ(tagged[metadataHeader + 3], 3);
  EXPECT_EQ(tagged[metadataHeader + 8 + 3], 106);
  const TransformMessage back = As<TransformMessage>(Decode(tagged));
  EXPECT_EQ(back.metadata, pose.metadata);
  EXPECT_TRUE(back.transform.matrix().isApprox(SamplePose(), 1e-6));
  EXPECT_EQ(WithCrc(tagged), tagged);  // the CRC covers the whole body
}

TEST(Version2Codec, CommandFromTheProtocolsLayout) {
  const std::string xml = "<Command Name=\"RequestChannelIds\"></Command>";
  const CommandMessage command =
      As<CommandMessage>(Decode(wire::Version2Command("Slicer", 17, "RequestChannelIds", xml)));
  EXPECT_FALSE(command.reply);
  EXPECT_EQ(command.deviceName, "Slicer");
  EXPECT_EQ(command.commandId, 17u);
  EXPECT_EQ(command.commandName, "RequestChannelIds");
  EXPECT_EQ(command.text, xml);

  // A name filling all 128 bytes has no NUL and is still read whole.
  const std::string longName(128, 'N');
  const CommandMessage full = As<CommandMessage>(
      Decode(wire::Message(1, "COMMAND", "Client", 0.0, wire::CommandContent(1, longName, ""))));
  EXPECT_EQ(full.commandName, longName);
}

TEST(Version2Codec, CommandLengthAndEncodingAreChecked) {
  Bytes content = wire::CommandContent(1, "Start", "<Command/>");
  content.push_back('x');  // one byte more than the length says
  EXPECT_EQ(ErrorOf(wire::Message(2, "COMMAND", "C", 0.0, wire::Version2Body(content, {}))).field,
            "command length");
  const Bytes wide = wire::CommandContent(1, "Start", "<Command/>", 1015);
  EXPECT_EQ(ErrorOf(wire::Message(2, "COMMAND", "C", 0.0, wire::Version2Body(wide, {}))).field,
            "encoding");
  EXPECT_EQ(ErrorOf(wire::Message(2, "COMMAND", "C", 0.0, wire::Version2Body({1, 2, 3}, {}))).field,
            "body size");
}

TEST(Version2Codec, ReplyEncodesAsRtsCommandWithHeaderVersion2) {
  CommandMessage reply;
  reply.deviceName = "Slicer";
  reply.reply = true;
  reply.commandId = 17;
  reply.commandName = "RequestChannelIds";
  reply.text = "<CommandReply Status=\"SUCCESS\"/>";
  reply.metadata = {{"Status", "SUCCESS"}};
  const Bytes bytes = Encode(reply);
  ASSERT_EQ(bytes[1], 2);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(bytes.data()) + 2), "RTS_COMMAND");
  // Content right after the 12-byte extended header: the id, then the name.
  EXPECT_EQ(wire::Bytes(bytes.begin() + 70, bytes.begin() + 74), (wire::Bytes{0, 0, 0, 17}));
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(bytes.data()) + 74), reply.commandName);
  const CommandMessage back = As<CommandMessage>(Decode(bytes));
  EXPECT_TRUE(back.reply);
  EXPECT_EQ(back.text, reply.text);
  EXPECT_EQ(back.metadata, reply.metadata);
}

TEST(Version2Codec, UnencodableMetadataAndCommandsThrowInputError) {
  StringMessage text{"Name", 0.0, "t"};
  text.metadata = {{"", "no key"}};
  EXPECT_THROW(Encode(text), InputError);
  CommandMessage command;
  command.deviceName = "C";
  command.commandName = std::string(129, 'n');
  EXPECT_THROW(Encode(command), InputError);
}

}  // namespace
}  // namespace emtrust
