// Header-v2 metadata where messages are recorded: frame fields `<Device><Key>`, a pose's
// TransformStatus as its recorded status, and nothing that could not be read back.
#include <gtest/gtest.h>

#include <filesystem>

#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/MessageRecorder.h"

namespace emtrust {
namespace {

std::string TempPath(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "emtrust_recorder_metadata";
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

TransformMessage Pose(const std::string& name, double t, Metadata metadata = {}) {
  TransformMessage pose;
  pose.deviceName = name;
  pose.timestamp_s = t;
  pose.transform.translation() << t, 0, 0;
  pose.metadata = std::move(metadata);
  return pose;
}

TEST(MessageRecorderMetadata, FieldsPerDeviceAndKeyAndThePosesStatus) {
  const std::string path = TempPath("fields.igs.mha");
  MessageRecorder recorder(path);
  recorder.Record(
      Pose("ProbeToTracker", 1.0, {{"TransformStatus", "OK"}, {"MRMLNodeName", "Probe node"}}));
  recorder.Record(Pose("StylusToTracker", 1.0, {{"TransformStatus", "MISSING"}}));
  recorder.Record(Pose("ProbeToTracker", 2.0, {{"TransformValid", "0"}}));
  recorder.Record(StringMessage{"Note", 2.0, "hello", {{"Source", "Slicer"}}});
  recorder.Close();
  const Sequence recorded = ReadSequence(path);
  ASSERT_EQ(recorded.frameCount(), 2u);
  const SequenceFrame& first = recorded.frame(0);
  EXPECT_EQ(FindTransform(first, "ProbeToTracker")->status, TransformStatus::kOk);
  EXPECT_EQ(FindTransform(first, "StylusToTracker")->status, TransformStatus::kMissing);
  ASSERT_TRUE(FindField(first.fields, "ProbeToTrackerMRMLNodeName"));
  EXPECT_EQ(*FindField(first.fields, "ProbeToTrackerMRMLNodeName"), "Probe node");
  EXPECT_FALSE(FindField(first.fields, "StylusToTrackerTransformStatusTransformStatus"));
  const SequenceFrame& second = recorded.frame(1);
  EXPECT_EQ(FindTransform(second, "ProbeToTracker")->status, TransformStatus::kInvalid);
  EXPECT_EQ(*FindField(second.fields, "NoteText"), "hello");
  EXPECT_EQ(*FindField(second.fields, "NoteSource"), "Slicer");
  EXPECT_EQ(recorder.skippedFields(), 0u);
}

TEST(MessageRecorderMetadata, AFieldThatCannotBeWrittenIsLeftOutNotItsFrame) {
  const std::string path = TempPath("reserved.igs.mha");
  MessageRecorder recorder(path);
  // "<Device>Transform" is PLUS's matrix field: as metadata it cannot be a field of its own.
  recorder.Record(Pose("ProbeToTracker", 1.0, {{"Transform", "x"}, {"Good", "kept"}}));
  // A STRING's own field and a metadata key of the same name.
  recorder.Record(StringMessage{"Note", 1.0, "text", {{"Text", "clash"}}});
  // A nameless sender's key that is one of PLUS's own field names: the appender refuses the
  // frame with it, so the frame's metadata are left out and the frame is kept.
  recorder.Record(Pose("StylusToTracker", 2.0, {{"Depth", "5"}}));
  recorder.Record(StringMessage{"", 2.0, "nameless", {{"FrameNumber", "3"}}});
  recorder.Close();
  const Sequence recorded = ReadSequence(path);
  ASSERT_EQ(recorded.frameCount(), 2u);
  EXPECT_TRUE(FindTransform(recorded.frame(0), "ProbeToTracker"));
  EXPECT_EQ(*FindField(recorded.frame(0).fields, "ProbeToTrackerGood"), "kept");
  EXPECT_EQ(*FindField(recorded.frame(0).fields, "NoteText"), "text");
  EXPECT_TRUE(FindTransform(recorded.frame(1), "StylusToTracker"));
  EXPECT_EQ(*FindField(recorded.frame(1).fields, "Text"), "nameless");
  EXPECT_FALSE(FindField(recorded.frame(1).fields, "StylusToTrackerDepth"));
  EXPECT_EQ(recorder.skippedFields(), 4u);
  EXPECT_EQ(recorder.skipped(), 0u);
}

TEST(MessageRecorderMetadata, ImageMetadataGoesIntoTheImageFramesAndFilesAreListed) {
  const std::string path = TempPath("images.igs.mha");
  MessageRecorder recorder(path);
  ImageMessage image;
  image.deviceName = "Image_Reference";
  image.width = 4;
  image.height = 2;
  image.pixels.assign(8, 3);
  for (int i = 0; i < 3; ++i) {
    image.timestamp_s = 10.0 + i;
    image.metadata = {{"FrameNumber", std::to_string(i)}, {"Depth", " 50 mm "}};
    recorder.Record(image);
  }
  recorder.Record(Pose("ProbeToTracker", 10.0));
  recorder.Close();
  const std::vector<RecordedFile> files = recorder.Files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].path, path);
  EXPECT_EQ(files[0].frames, 1u);
  EXPECT_EQ(files[1].path, recorder.ImagePath("Image_Reference"));
  EXPECT_EQ(files[1].frames, 3u);
  const Sequence frames = ReadSequence(files[1].path);
  ASSERT_EQ(frames.frameCount(), 3u);
  EXPECT_EQ(*FindField(frames.frame(2).fields, "Image_ReferenceFrameNumber"), "2");
  EXPECT_EQ(*FindField(frames.frame(2).fields, "Image_ReferenceDepth"), "50 mm");
}

}  // namespace
}  // namespace emtrust
