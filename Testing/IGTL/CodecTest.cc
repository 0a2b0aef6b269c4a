#include <gtest/gtest.h>
#include <igtlTransformMessage.h>
#include <igtl_image.h>
#include <igtl_util.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "Core/Geometry/InputError.h"
#include "IGTL/MessageCodec.h"
#include "IGTL/MessageFramer.h"

namespace emtrust {
namespace {

TransformMessage SampleTransform() {
  TransformMessage message;
  message.deviceName = "ProbeToTracker";
  message.transform = MakeRigid(Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(),
                                Eigen::Vector3d(12.5, -40.25, 310.0));
  message.timestamp_s = 1234.5;
  return message;
}

ImageMessage SampleImage(PixelFormat format) {
  ImageMessage image;
  image.deviceName = "Image_Reference";
  image.timestamp_s = 99.25;
  image.format = format;
  image.width = 7;
  image.height = 5;
  image.spacing_mm = {0.2, 0.3, 1.0};
  image.imageToReference = MakeRigid(Eigen::Quaterniond(0.7, 0.0, 0.7, 0.1).normalized(),
                                     Eigen::Vector3d(-5.0, 6.0, 70.0));
  image.pixels.resize(static_cast<std::size_t>(7 * 5 * ComponentCount(format)));
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = static_cast<uint8_t>(i * 7);
  return image;
}

template <class T>
T DecodedAs(const DecodeResult& result) {
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().Describe());
  return result.ok() ? std::get<T>(result.message()) : T{};
}

DecodeError ErrorOf(const Bytes& bytes, const DecodeLimits& limits = {}) {
  const DecodeResult result = Decode(bytes, limits);
  EXPECT_FALSE(result.ok());
  return result.ok() ? DecodeError{} : result.error();
}

constexpr std::size_t kBodySizeOffset = 42;  // version 2 + type 12 + name 20 + timestamp 8
constexpr std::size_t kCrcOffset = 50;

void PutBigEndian64(Bytes* bytes, std::size_t offset, std::uint64_t value) {
  for (int i = 7; i >= 0; --i, value >>= 8)
    (*bytes)[offset + static_cast<std::size_t>(i)] = value & 0xff;
}

// The message with its body replaced, and the header's size and CRC made to match, so that the
// edited body gets past framing and CRC to the content checks.
Bytes Reframed(const Bytes& message, const Bytes& body) {
  Bytes out(message.begin(), message.begin() + kIgtlHeaderSize);
  out.insert(out.end(), body.begin(), body.end());
  PutBigEndian64(&out, kBodySizeOffset, body.size());
  Bytes copy = body;
  PutBigEndian64(&out, kCrcOffset, crc64(copy.data(), copy.size(), crc64(nullptr, 0, 0ULL)));
  return out;
}

Bytes BodyOf(const Bytes& message) {
  return Bytes(message.begin() + kIgtlHeaderSize, message.end());
}

// A TRANSFORM packed by the library itself from any float matrix, rigid or not.
Bytes RawTransform(const char* name, const igtl::Matrix4x4& matrix) {
  igtl::TransformMessage::Pointer wire = igtl::TransformMessage::New();
  wire->SetDeviceName(name);
  igtl::Matrix4x4 copy;
  std::memcpy(copy, matrix, sizeof copy);
  wire->SetMatrix(copy);
  wire->Pack();
  const auto* p = static_cast<const std::uint8_t*>(wire->GetPackPointer());
  return Bytes(p, p + wire->GetPackSize());
}

TEST(IgtlCodec, TransformRoundTripKeepsNameTimeAndPoseToFloatPrecision) {
  const TransformMessage sent = SampleTransform();
  const Bytes bytes = Encode(sent);
  ASSERT_EQ(bytes.size(), kIgtlHeaderSize + 48);
  const auto got = DecodedAs<TransformMessage>(Decode(bytes));
  EXPECT_EQ(got.deviceName, sent.deviceName);
  EXPECT_NEAR(got.timestamp_s, sent.timestamp_s, 1e-6);
  EXPECT_TRUE(got.transform.isApprox(sent.transform, 1e-6)) << got.transform.matrix() << "\nvs\n"
                                                            << sent.transform.matrix();
}

TEST(IgtlCodec, ImageRoundTripGrayAndRgbKeepPixelsSpacingAndPose) {
  for (PixelFormat format : {PixelFormat::kGray8, PixelFormat::kRgb8}) {
    const ImageMessage sent = SampleImage(format);
    const auto got = DecodedAs<ImageMessage>(Decode(Encode(sent)));
    EXPECT_EQ(got.deviceName, sent.deviceName);
    EXPECT_EQ(got.format, format);
    EXPECT_EQ(got.width, sent.width);
    EXPECT_EQ(got.height, sent.height);
    EXPECT_EQ(got.pixels, sent.pixels);
    EXPECT_TRUE(got.spacing_mm.isApprox(sent.spacing_mm, 1e-6));
    EXPECT_TRUE(got.imageToReference.isApprox(sent.imageToReference, 1e-5));
    EXPECT_NEAR(got.timestamp_s, sent.timestamp_s, 1e-6);
  }
}

TEST(IgtlCodec, ImageOriginOnTheWireIsTheImageCentre) {
  ImageMessage image = SampleImage(PixelFormat::kGray8);
  image.imageToReference = Rigid3::Identity();
  image.imageToReference.translation() = Eigen::Vector3d(10.0, 20.0, 30.0);
  const Bytes bytes = Encode(image);
  igtl_image_header header;
  std::memcpy(&header, &bytes[kIgtlHeaderSize], sizeof header);
  igtl_image_convert_byte_order(&header);
  const float* origin = &header.matrix[9];
  EXPECT_FLOAT_EQ(origin[0], 10.0f + 3 * 0.2f);  // (7 − 1) / 2 pixels of 0.2 mm
  EXPECT_FLOAT_EQ(origin[1], 20.0f + 2 * 0.3f);  // (5 − 1) / 2 pixels of 0.3 mm
  EXPECT_FLOAT_EQ(origin[2], 30.0f);
}

TEST(IgtlCodec, StringAndStatusRoundTrip) {
  const StringMessage text{"Command", 5.0, "Grüße, B-scan ✓"};
  const auto gotText = DecodedAs<StringMessage>(Decode(Encode(text)));
  EXPECT_EQ(gotText.text, text.text);
  EXPECT_EQ(gotText.deviceName, "Command");

  const StatusMessage status{"Tracker", 6.0, 2, -77, "SensorLost", "tip sensor out of volume"};
  const auto got = DecodedAs<StatusMessage>(Decode(Encode(status)));
  EXPECT_EQ(got.code, 2);
  EXPECT_EQ(got.subCode, -77);
  EXPECT_EQ(got.errorName, "SensorLost");
  EXPECT_EQ(got.statusText, "tip sensor out of volume");
}

TEST(IgtlCodec, EncodeRejectsWhatCannotGoOnTheWire) {
  TransformMessage longName = SampleTransform();
  longName.deviceName = "TipRedundToTrackerXYZ";  // 21 characters
  EXPECT_THROW(Encode(longName), InputError);
  ImageMessage wrongPixels = SampleImage(PixelFormat::kRgb8);
  wrongPixels.pixels.pop_back();
  try {
    Encode(wrongPixels);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Image_Reference"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("105 bytes"), std::string::npos) << e.what();
  }
}

TEST(IgtlCodec, GarbageHeaderIsBadHeaderAndNotSkippable) {
  Bytes garbage(kIgtlHeaderSize, 0x01);
  const DecodeError error = ErrorOf(garbage);
  EXPECT_EQ(error.kind, DecodeErrorKind::kBadHeader);
  EXPECT_FALSE(error.Skippable());
  Bytes wrongVersion = Encode(SampleTransform());
  wrongVersion[1] = 9;
  EXPECT_EQ(ErrorOf(wrongVersion).kind, DecodeErrorKind::kBadHeader);
  EXPECT_NE(ErrorOf(wrongVersion).Describe().find("header version: expected 1 or 2, got 9"),
            std::string::npos)
      << ErrorOf(wrongVersion).Describe();
}

TEST(IgtlCodec, BodyOverTheLimitIsRejectedBeforeAnyBodyIsRead) {
  Bytes bytes = Encode(SampleTransform());
  PutBigEndian64(&bytes, kBodySizeOffset, std::numeric_limits<std::uint64_t>::max());
  const DecodeError error = ErrorOf(bytes);
  EXPECT_EQ(error.kind, DecodeErrorKind::kBodyTooLarge);
  EXPECT_EQ(error.deviceName, "ProbeToTracker");
  DecodeLimits tight;
  tight.maxBodyBytes = 40;
  EXPECT_EQ(ErrorOf(Encode(SampleTransform()), tight).kind, DecodeErrorKind::kBodyTooLarge);
}

TEST(IgtlCodec, CrcMismatchIsReportedAndSkippable) {
  Bytes bytes = Encode(SampleTransform());
  bytes.back() ^= 0x40;
  const DecodeError error = ErrorOf(bytes);
  EXPECT_EQ(error.kind, DecodeErrorKind::kCrcMismatch);
  EXPECT_TRUE(error.Skippable());
  EXPECT_NE(error.Describe().find("TRANSFORM 'ProbeToTracker'"), std::string::npos);
}

TEST(IgtlCodec, UnknownTypeIsReportedAsSuchAndSkippable) {
  Bytes bytes = Encode(SampleTransform());
  std::memcpy(&bytes[2], "POSITION\0\0\0\0", 12);
  const DecodeError error = ErrorOf(bytes);
  EXPECT_EQ(error.kind, DecodeErrorKind::kUnknownType);
  EXPECT_EQ(error.deviceType, "POSITION");
  EXPECT_TRUE(error.Skippable());
}

TEST(IgtlCodec, TruncatedHeaderAndBodyAreTruncated) {
  const Bytes bytes = Encode(SampleImage(PixelFormat::kGray8));
  EXPECT_EQ(ErrorOf(Bytes(bytes.begin(), bytes.begin() + 20)).kind, DecodeErrorKind::kTruncated);
  const DecodeError error = ErrorOf(Bytes(bytes.begin(), bytes.end() - 1));
  EXPECT_EQ(error.kind, DecodeErrorKind::kTruncated);
  EXPECT_EQ(error.deviceName, "Image_Reference");
  EXPECT_EQ(error.field, "body");
}

TEST(IgtlCodec, ReframedBodyOfAGoodMessageStillDecodes) {
  const Bytes bytes = Encode(SampleTransform());
  EXPECT_TRUE(Decode(Reframed(bytes, BodyOf(bytes))).ok());
}

TEST(IgtlCodec, NanTransformIsReportedWithItsName) {
  igtl::Matrix4x4 m;
  igtl::IdentityMatrix(m);
  m[1][3] = std::numeric_limits<float>::quiet_NaN();
  const DecodeError error = ErrorOf(RawTransform("TipToEmTracker", m));
  EXPECT_EQ(error.kind, DecodeErrorKind::kBadContent);
  EXPECT_EQ(error.deviceName, "TipToEmTracker");
  EXPECT_EQ(error.field, "matrix");
  EXPECT_NE(error.Describe().find("at (1, 3)"), std::string::npos) << error.Describe();
}

TEST(IgtlCodec, NonRigidTransformIsReportedWithItsName) {
  igtl::Matrix4x4 m;
  igtl::IdentityMatrix(m);
  m[0][0] = 2.0f;  // scaled
  const DecodeError error = ErrorOf(RawTransform("ShaftToEmTracker", m));
  EXPECT_EQ(error.kind, DecodeErrorKind::kBadContent);
  EXPECT_EQ(error.expected, "a rigid transform");
  EXPECT_NE(error.Describe().find("TRANSFORM 'ShaftToEmTracker': bad content: matrix"),
            std::string::npos)
      << error.Describe();
}

TEST(IgtlCodec, TransformBodyOfTheWrongSizeIsCaughtBeforeTheLibraryReadsIt) {
  const Bytes bytes = Encode(SampleTransform());
  const Bytes body = BodyOf(bytes);
  const DecodeError error = ErrorOf(Reframed(bytes, Bytes(body.begin(), body.begin() + 20)));
  EXPECT_EQ(error.field, "body size");
  EXPECT_EQ(error.expected, "48 bytes");
}

TEST(IgtlCodec, ImageWhosePixelsDoNotMatchItsSizeNamesBoth) {
  const Bytes bytes = Encode(SampleImage(PixelFormat::kRgb8));
  Bytes body = BodyOf(bytes);
  body.resize(body.size() - 3);
  const DecodeError error = ErrorOf(Reframed(bytes, body));
  EXPECT_EQ(error.kind, DecodeErrorKind::kBadContent);
  EXPECT_EQ(error.deviceName, "Image_Reference");
  EXPECT_EQ(error.field, "pixel data");
  EXPECT_EQ(error.expected, "105 bytes for 7x5x3");
  EXPECT_EQ(error.got, "102 bytes");
  const DecodeError shortHeader = ErrorOf(Reframed(bytes, Bytes(body.begin(), body.begin() + 10)));
  EXPECT_EQ(shortHeader.field, "body size");
}

TEST(IgtlCodec, StringLengthBeyondItsBodyIsCaught) {
  const Bytes bytes = Encode(StringMessage{"Command", 1.0, "hello"});
  Bytes body = BodyOf(bytes);
  body[3] = 200;  // length field claims 200 bytes
  const DecodeError error = ErrorOf(Reframed(bytes, body));
  EXPECT_EQ(error.field, "string length");
  body[3] = 5;
  body[4] = 0xff;  // not UTF-8
  EXPECT_EQ(ErrorOf(Reframed(bytes, body)).field, "text");
}

TEST(IgtlCodec, StatusWithoutTerminatorIsCaught) {
  const Bytes bytes = Encode(StatusMessage{"Tracker", 1.0, 1, 0, "OK", "fine"});
  Bytes body = BodyOf(bytes);
  body.back() = 'x';
  const DecodeError error = ErrorOf(Reframed(bytes, body));
  EXPECT_EQ(error.field, "status string");
  EXPECT_EQ(ErrorOf(Reframed(bytes, Bytes(body.begin(), body.begin() + 30))).field,
            "status string");
}

TEST(IgtlCodec, FramerDecodesAByteAtATimeAndSkipsWhatItCanSkip) {
  Bytes stream = Encode(SampleTransform());
  Bytes unknown = Encode(SampleTransform());
  std::memcpy(&unknown[2], "POSITION\0\0\0\0", 12);
  stream.insert(stream.end(), unknown.begin(), unknown.end());
  const Bytes image = Encode(SampleImage(PixelFormat::kGray8));
  stream.insert(stream.end(), image.begin(), image.end());
  MessageFramer framer;
  std::vector<DecodeResult> results;
  for (std::uint8_t byte : stream) {
    framer.Append(&byte, 1);
    while (auto result = framer.Next()) results.push_back(std::move(*result));
  }
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0].ok());
  EXPECT_EQ(results[1].error().kind, DecodeErrorKind::kUnknownType);
  EXPECT_TRUE(results[2].ok());
  EXPECT_FALSE(framer.Broken());
  EXPECT_EQ(framer.PendingBytes(), 0u);
}

TEST(IgtlCodec, FramerStopsAtGarbage) {
  MessageFramer framer;
  Bytes garbage(100, 0xee);
  framer.Append(garbage.data(), garbage.size());
  auto result = framer.Next();
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->error().kind, DecodeErrorKind::kBadHeader);
  EXPECT_TRUE(framer.Broken());
  EXPECT_FALSE(framer.Next().has_value());
}

// A transform, a 100×100 B-scan and another transform, as one stream.
Bytes StreamWithAnImageBetweenTwoTransforms(Bytes* image) {
  ImageMessage bscan = SampleImage(PixelFormat::kGray8);
  bscan.width = bscan.height = 100;
  bscan.pixels.assign(100 * 100, 0);
  for (std::size_t i = 0; i < bscan.pixels.size(); ++i) bscan.pixels[i] = std::uint8_t(i % 251);
  *image = Encode(bscan);
  Bytes stream = Encode(SampleTransform());
  stream.insert(stream.end(), image->begin(), image->end());
  const Bytes second = Encode(SampleTransform());
  stream.insert(stream.end(), second.begin(), second.end());
  return stream;
}

// Received straight into the framer `chunk` bytes at a time, as IgtlClient receives.
std::vector<std::variant<DecodeResult, UndecodedMessage>> ReceivedInChunks(MessageFramer& framer,
                                                                           const Bytes& stream,
                                                                           std::size_t chunk) {
  std::vector<std::variant<DecodeResult, UndecodedMessage>> out;
  for (std::size_t at = 0; at < stream.size();) {
    std::size_t room = 0;
    std::uint8_t* into = framer.ReceiveBuffer(&room);
    EXPECT_GT(room, 0u);
    const std::size_t n = std::min({room, chunk, stream.size() - at});
    std::memcpy(into, stream.data() + at, n);
    framer.Commit(n);
    at += n;
    while (auto framed = framer.NextFramed()) out.push_back(std::move(*framed));
  }
  return out;
}

TEST(IgtlCodec, FramerReceivesALargeMessageIntoABufferOfItsOwnAndHandsItOverUndecoded) {
  Bytes image;
  const Bytes stream = StreamWithAnImageBetweenTwoTransforms(&image);
  for (const std::size_t chunk :
       {std::size_t{1}, std::size_t{61}, std::size_t{777}, stream.size()}) {
    MessageFramer framer({}, 5000, BufferPool::Create());
    const auto framed = ReceivedInChunks(framer, stream, chunk);
    ASSERT_EQ(framed.size(), 3u) << chunk;
    EXPECT_TRUE(std::get<DecodeResult>(framed[0]).ok());
    // Exactly the image's bytes: none of the next message was received into its buffer.
    EXPECT_EQ(*std::get<UndecodedMessage>(framed[1]), image) << chunk;
    EXPECT_NEAR(DecodedAs<TransformMessage>(std::get<DecodeResult>(framed[2])).timestamp_s, 1234.5,
                1e-6);
    EXPECT_EQ(framer.PendingBytes(), 0u);
  }
}

TEST(IgtlCodec, FramerDecodesTheSameWhetherOrNotLargeMessagesGetTheirOwnBuffer) {
  Bytes image;
  const Bytes stream = StreamWithAnImageBetweenTwoTransforms(&image);
  MessageFramer plain;
  MessageFramer owning({}, 100);
  std::vector<Message> fromPlain, fromOwning;
  for (std::size_t at = 0; at < stream.size(); at += 1000) {
    const std::size_t n = std::min<std::size_t>(1000, stream.size() - at);
    plain.Append(stream.data() + at, n);
    owning.Append(stream.data() + at, n);
    while (auto result = plain.Next()) fromPlain.push_back(result->message());
    while (auto result = owning.Next()) fromOwning.push_back(result->message());
  }
  ASSERT_EQ(fromPlain.size(), 3u);
  ASSERT_EQ(fromOwning.size(), 3u);
  EXPECT_EQ(std::get<ImageMessage>(fromOwning[1]).pixels,
            std::get<ImageMessage>(fromPlain[1]).pixels);
  EXPECT_EQ(std::get<ImageMessage>(fromOwning[1]).width, 100);
  EXPECT_EQ(std::get<TransformMessage>(fromOwning[2]).deviceName, "ProbeToTracker");
}

}  // namespace
}  // namespace emtrust
