// What the device server sends for a recording and a device set, checked without sockets: the
// plan's messages per sample, the pacing on a stepped clock, and PLUS's own N-wire phantom
// device set and recording against what PlusServer puts on the wire for them.
#include <gtest/gtest.h>
#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>

#include "Core/Geometry/InputError.h"
#include "DeviceTestData.h"
#include "IGTL/Devices/ReplaySource.h"
#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/ServePlanSlot.h"
#include "IGTL/Devices/Streamer.h"
#include "IGTL/MessageCodec.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceStream.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

// A clock that jumps to whatever time is waited for, and stops the run after `maxSleeps`.
class SteppedClock : public StreamClock {
 public:
  explicit SteppedClock(double start_s, int maxSleeps, std::atomic<bool>* stop)
      : now_s_(start_s), sleepsLeft_(maxSleeps), stop_(stop) {}
  double Now_s() override { return now_s_; }
  bool SleepUntil(double time_s, const std::atomic<bool>&) override {
    if (sleepsLeft_-- == 0) *stop_ = true;
    if (*stop_) return false;
    now_s_ = std::max(now_s_, time_s);
    return true;
  }

 private:
  double now_s_;
  int sleepsLeft_;
  std::atomic<bool>* stop_;
};

ReplaySource SmallSource(int frames, bool repeat) {
  return ReplaySource(SequenceStream::FromBytes(FormatSequence(testing::SmallRecording(frames),
                                                               SequenceFormat::kMetaImage),
                                                "small.igs.mha"),
                      repeat, "small.igs.mha");
}

PlusServerConfig SmallConfig(bool sendValidOnly = true) {
  return ReadPlusServerConfig(
      PlusConfiguration::Parse(testing::SmallDeviceSet("small.igs.mha", sendValidOnly), "set.xml"));
}

std::vector<std::string> Names(const std::vector<Message>& messages) {
  std::vector<std::string> names;
  for (const Message& m : messages) names.push_back(DeviceName(m));
  return names;
}

TEST(DevicesReplay, ConfigSelectsComputesAndLeavesOutInvalidPoses) {
  ReplaySource source = SmallSource(2, false);
  const ServePlan plan = ServePlan::FromConfig(SmallConfig(), source, "set.xml");
  const std::vector<Message> even = plan.Messages(*source.Next(), 5.0);
  EXPECT_EQ(Names(even), (std::vector<std::string>{"ProbeToTracker", "ProbeToReference",
                                                   "StylusToTracker", "Image_Reference"}));
  // SendValidTransformsOnly: the out-of-view stylus of frame 1 is not sent at all.
  const std::vector<Message> odd = plan.Messages(*source.Next(), 5.1);
  EXPECT_EQ(Names(odd),
            (std::vector<std::string>{"ProbeToTracker", "ProbeToReference", "Image_Reference"}));
  const auto& computed = std::get<TransformMessage>(even[1]);
  EXPECT_LT((computed.transform.matrix() -
             testing::ReferenceToTracker().inverse() * testing::ProbeToTracker())
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  EXPECT_EQ(computed.timestamp_s, 5.0);
}

TEST(DevicesReplay, WithoutSendValidTransformsOnlyAnInvalidPoseGoesOutAsIdentity) {
  ReplaySource source = SmallSource(2, false);
  const ServePlan plan = ServePlan::FromConfig(SmallConfig(false), source, "set.xml");
  source.Next();
  const std::vector<Message> odd = plan.Messages(*source.Next(), 0.0);
  ASSERT_EQ(Names(odd)[2], "StylusToTracker");
  EXPECT_TRUE(std::get<TransformMessage>(odd[2]).transform.matrix().isIdentity());
}

TEST(DevicesReplay, ImageCarriesTheCalibratedPlacementAndPixels) {
  ReplaySource source = SmallSource(1, false);
  const ServePlan plan = ServePlan::FromConfig(SmallConfig(), source, "set.xml");
  const auto image = std::get<ImageMessage>(plan.Messages(*source.Next(), 0.0).back());
  EXPECT_EQ(image.width, testing::kImageWidth);
  EXPECT_EQ(image.height, testing::kImageHeight);
  // Single precision, as PlusServer puts the matrix on the wire.
  EXPECT_LT((image.spacing_mm - Eigen::Vector3d::Constant(testing::kPixelSize_mm)).norm(), 1e-7);
  const Eigen::Matrix4d imageToReference =
      testing::ReferenceToTracker().inverse() * testing::ProbeToTracker() * testing::ImageToProbe();
  // Pixel (i, j) at imageToReference · (i, j, 0): the first pixel's centre and unit axes.
  EXPECT_LT((image.imageToReference.translation() - imageToReference.topRightCorner<3, 1>()).norm(),
            1e-4);
  EXPECT_LT((image.imageToReference.linear() * testing::kPixelSize_mm -
             imageToReference.topLeftCorner<3, 3>())
                .norm(),
            1e-6);
  EXPECT_EQ(image.pixels,
            std::vector<std::uint8_t>(testing::kImageWidth * testing::kImageHeight, 0));
}

TEST(DevicesReplay, ReplayAloneServesEverythingUnderItsOwnName) {
  ReplaySource source = SmallSource(1, false);
  const ServePlan plan = ServePlan::Everything(source, "small.igs.mha");
  const std::vector<Message> messages = plan.Messages(*source.Next(), 0.0);
  EXPECT_EQ(Names(messages), (std::vector<std::string>{"ProbeToTracker", "ReferenceToTracker",
                                                       "StylusToTracker", "Image"}));
  const auto& image = std::get<ImageMessage>(messages.back());
  EXPECT_TRUE(image.imageToReference.matrix().isIdentity());
  EXPECT_TRUE(image.spacing_mm.isOnes());
}

TEST(DevicesReplay, RequestsThatCannotBeMetFailAtStartWithTheirNames) {
  ReplaySource source = SmallSource(1, false);
  PlusServerConfig config = SmallConfig();
  config.transformNames.push_back("NeedleToReference");
  EXPECT_THROW(
      {
        try {
          ServePlan::FromConfig(config, source, "set.xml");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("NeedleToReference"), std::string::npos);
          throw;
        }
      },
      InputError);
  config = SmallConfig();
  config.images[0].name = "Video";
  EXPECT_THROW(ServePlan::FromConfig(config, source, "set.xml"), InputError);
}

TEST(DevicesReplay, StreamerPacesByRecordedTimeAndRepeatKeepsTimeGoingForward) {
  ReplaySource source = SmallSource(3, true);
  const ServePlan plan = ServePlan::Everything(source, "small.igs.mha");
  std::vector<double> times_s;
  std::atomic<bool> stop{false};
  SteppedClock clock(1000.0, 7, &stop);
  Streamer streamer(
      source, plan,
      [&](const Message& m) {
        if (DeviceName(m) == "Image") times_s.push_back(std::get<ImageMessage>(m).timestamp_s);
      },
      clock);
  const StreamStats stats = streamer.Run(stop);
  EXPECT_FALSE(stats.sourceEnded);
  ASSERT_EQ(stats.samples, 7u);
  ASSERT_EQ(times_s.size(), 7u);
  // Two loops of three frames 0.1 s apart, the next loop one mean interval after the last.
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    EXPECT_NEAR(times_s[k], 1000.0 + 0.1 * k, 1e-9) << k;
  }
}

TEST(DevicesReplay, StreamerEndsWithTheRecordingWithoutRepeat) {
  ReplaySource source = SmallSource(3, false);
  const ServePlan plan = ServePlan::Everything(source, "small.igs.mha");
  std::atomic<bool> stop{false};
  SteppedClock clock(0.0, 100, &stop);
  std::size_t messages = 0;
  const StreamStats stats = Streamer(
                                source, plan, [&](const Message&) { ++messages; }, clock)
                                .Run(stop);
  EXPECT_TRUE(stats.sourceEnded);
  EXPECT_EQ(stats.samples, 3u);
  // Four messages a frame, less the out-of-view stylus of frame 1 (SendValidTransformsOnly).
  EXPECT_EQ(messages, 3u * 4u - 1u);
}

// UpdateTransform's path: a plan put into the slot while streaming serves the next sample on,
// whole; the sample under way keeps the plan it started with.
TEST(DevicesReplay, StreamerServesEachSampleByThePlanInTheSlotWhenItIsDue) {
  ReplaySource source = SmallSource(3, false);
  PlusServerConfig config = SmallConfig();
  ServePlanSlot slot(ServePlan::FromConfig(config, source, "set.xml"));
  config.coordinateDefinitions[0].matrix.topLeftCorner<3, 3>() *= 2.0;  // twice the pixel size
  const ServePlan doubled = ServePlan::FromConfig(config, source, "set.xml");
  std::atomic<bool> stop{false};
  SteppedClock clock(0.0, 100, &stop);
  std::vector<double> spacings_mm;
  Streamer streamer(
      source, slot,
      [&](const Message& message) {
        if (const auto* image = std::get_if<ImageMessage>(&message)) {
          spacings_mm.push_back(image->spacing_mm.x());
          if (spacings_mm.size() == 1) slot.Replace(doubled);
        }
      },
      clock);
  EXPECT_TRUE(streamer.Run(stop).sourceEnded);
  ASSERT_EQ(spacings_mm.size(), 3u);
  EXPECT_NEAR(spacings_mm[1], 2.0 * spacings_mm[0], 1e-5 * spacings_mm[0]);
  EXPECT_NEAR(spacings_mm[2], spacings_mm[1], 1e-5 * spacings_mm[1]);
}

// What PlusServer sends for its own N-wire phantom device set. Derived from PlusLib (see
// PlusImageMessage.h): TRANSFORM ProbeToTracker, ReferenceToTracker, ProbeToReference
// (= ReferenceToTracker⁻¹ · ProbeToTracker) and IMAGE "Image_Reference", 820x616 8-bit grey,
// whose wire matrix is ImageToReference = ReferenceToTracker⁻¹ · ProbeToTracker · ImageToProbe:
// spacing 0.08 mm on each axis (the columns of ImageToProbe), origin at pixel (409.5, 307.5).
TEST(DevicesReplay, PlusNwirePhantomServesWhatPlusServerServes) {
  EMTRUST_REQUIRE_PLUS_DATA(configPath, "PlusDeviceSet_Server_Sim_NwirePhantom.xml");
  const PlusServerConfig config = LoadPlusServerConfig(configPath);
  const auto recording =
      std::make_shared<const Sequence>(ReadSequence(config.savedDataSource->sequenceFile));
  ReplaySource source(SequenceStream(config.savedDataSource->sequenceFile), false,
                      config.savedDataSource->sequenceFile);
  const ServePlan plan = ServePlan::FromConfig(config, source, configPath);
  const std::vector<Message> messages = plan.Messages(*source.Next(), 1.7e9);
  ASSERT_EQ(Names(messages), (std::vector<std::string>{"ProbeToTracker", "ReferenceToTracker",
                                                       "ProbeToReference", "Image_Reference"}));

  const SequenceFrame& frame = recording->frame(0);
  const Eigen::Matrix4d probeToTracker = FindTransform(frame, "ProbeToTracker")->matrix;
  const Eigen::Matrix4d referenceToTracker = FindTransform(frame, "ReferenceToTracker")->matrix;
  Eigen::Matrix4d imageToProbe;
  imageToProbe << 0, 0.08, 0, 11, -0.08, 0, 0, 50, 0, 0, 0.08, 0, 0, 0, 0, 1;
  const Eigen::Matrix4d imageToReference =
      referenceToTracker.inverse() * probeToTracker * imageToProbe;
  EXPECT_LT((std::get<TransformMessage>(messages[2]).transform.matrix() -
             referenceToTracker.inverse() * probeToTracker)
                .cwiseAbs()
                .maxCoeff(),
            1e-9);

  // Decode the bytes as a receiver (Slicer, via igtl::ImageMessage) does.
  const Bytes bytes = Encode(messages[3]);
  igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
  header->InitPack();
  std::memcpy(header->GetPackPointer(), bytes.data(), header->GetPackSize());
  header->Unpack();
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  wire->SetMessageHeader(header);
  wire->AllocatePack();
  std::memcpy(wire->GetPackBodyPointer(), bytes.data() + header->GetPackSize(),
              wire->GetPackBodySize());
  ASSERT_TRUE(wire->Unpack(1) & igtl::MessageHeader::UNPACK_BODY);
  int size[3];
  float spacing[3];
  float origin[3];
  wire->GetDimensions(size);
  wire->GetSpacing(spacing);
  wire->GetOrigin(origin);
  EXPECT_EQ(std::string(wire->GetDeviceName()), "Image_Reference");
  EXPECT_EQ(size[0], 820);
  EXPECT_EQ(size[1], 616);
  EXPECT_EQ(size[2], 1);
  EXPECT_EQ(wire->GetScalarType(), igtl::ImageMessage::TYPE_UINT8);
  EXPECT_EQ(wire->GetNumComponents(), 1);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(spacing[a], 0.08, 1e-6) << a;
  const Eigen::Vector4d centre = imageToReference * Eigen::Vector4d(409.5, 307.5, 0, 1);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(origin[a], centre(a), 1e-3) << a;
}

// PlusServer's spacing, frame by frame: the float norms of the float columns of each frame's
// ImageToReference. It differs between frames in the seventh digit, and every frame is within
// the tolerance of one stream's geometry of the first.
TEST(DevicesReplay, PlusNwirePhantomImagesCarryPlusServersFloatSpacingFrameByFrame) {
  EMTRUST_REQUIRE_PLUS_DATA(configPath, "PlusDeviceSet_Server_Sim_NwirePhantom.xml");
  const PlusServerConfig config = LoadPlusServerConfig(configPath);
  const auto recording =
      std::make_shared<const Sequence>(ReadSequence(config.savedDataSource->sequenceFile));
  ReplaySource source(SequenceStream(config.savedDataSource->sequenceFile), false,
                      config.savedDataSource->sequenceFile);
  const ServePlan plan = ServePlan::FromConfig(config, source, configPath);
  Eigen::Matrix4d imageToProbe;
  imageToProbe << 0, 0.08, 0, 11, -0.08, 0, 0, 50, 0, 0, 0.08, 0, 0, 0, 0, 1;
  std::set<double> spacings;
  std::optional<Eigen::Vector3d> first;
  for (std::size_t k = 0; k < recording->frameCount(); ++k) {
    const std::vector<Message> messages = plan.Messages(*source.Next(), 1.7e9);
    const auto& image = std::get<ImageMessage>(messages.back());
    const SequenceFrame& frame = recording->frame(k);
    const Eigen::Matrix4d imageToReference =
        FindTransform(frame, "ReferenceToTracker")->matrix.inverse() *
        FindTransform(frame, "ProbeToTracker")->matrix * imageToProbe;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f axis = imageToReference.block<3, 1>(0, c).cast<float>();
      const float plus = std::sqrt(axis.x() * axis.x() + axis.y() * axis.y() + axis.z() * axis.z());
      EXPECT_NEAR(image.spacing_mm(c), plus, 1.2e-7 * plus) << "frame " << k << ", axis " << c;
    }
    spacings.insert(image.spacing_mm.x());
    if (!first) first = image.spacing_mm;
    EXPECT_TRUE(NearlyEqual(*first, image.spacing_mm)) << "frame " << k;

    const DecodeResult decoded = Decode(Encode(image));
    ASSERT_TRUE(decoded.ok()) << decoded.error().Describe();
    const auto& received = std::get<ImageMessage>(decoded.message());
    EXPECT_LT(((received.spacing_mm - image.spacing_mm).array() / image.spacing_mm.array())
                  .abs()
                  .maxCoeff(),
              2.5e-7)
        << "frame " << k;
  }
  std::printf("PLUS N-wire phantom: %zu frames, %zu distinct x spacings from %.9g to %.9g mm\n",
              recording->frameCount(), spacings.size(), *spacings.begin(), *spacings.rbegin());
  EXPECT_GT(spacings.size(), 10u) << "PlusServer's spacing jitters from frame to frame";
}

}  // namespace
}  // namespace emtrust
