#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "SequenceTestSupport.h"

namespace emtrust {
namespace {

using testing::GreyGeometry;
using testing::MakeTestSequence;
using testing::ReadFileBytes;
using testing::SameSequence;
using testing::TemporaryFolder;
using testing::WriteFileBytes;

// A tracker-only header as PLUS writes it, up to the frame fields.
constexpr std::string_view kTrackerOnlyStart =
    "ObjectType = Image\n"
    "NDims = 3\n"
    "AnatomicalOrientation = RAI\n"
    "BinaryData = True\n"
    "BinaryDataByteOrderMSB = False\n"
    "CenterOfRotation = 0 0 0\n"
    "CompressedData = False\n"
    "DimSize = 0 0 2\n"
    "Kinds = domain domain list\n"
    "ElementSpacing = 1 1 1\n"
    "ElementType = MET_OTHER\n"
    "Offset = 0 0 0\n"
    "TransformMatrix = 1 0 0 0 1 0 0 0 1\n"
    "UltrasoundImageOrientation = XX\n";

constexpr std::string_view kTwoFrames =
    "Seq_Frame0000_ProbeToTrackerTransform = 1 2 3 4 5 6 7 8 9 10 11 12 0 0 0 1\n"
    "Seq_Frame0000_ProbeToTrackerTransformStatus = OK\n"
    "Seq_Frame0000_Timestamp = 10.5\n"
    "Seq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
    "Seq_Frame0001_ProbeToTrackerTransformStatus = OUT_OF_VIEW\n"
    "Seq_Frame0001_Timestamp = 10.6\n";

Sequence Parse(std::string_view text) { return ParseSequence(text, "test.igs.mha"); }

std::string TrackerOnly(std::string_view frames) {
  return std::string(kTrackerOnlyStart) + std::string(frames) + "ElementDataFile = LOCAL\n";
}

TEST(SequenceReaderTest, ReadsTrackerOnlyFileAsPlusWritesIt) {
  const Sequence sequence = Parse(TrackerOnly(kTwoFrames));
  EXPECT_FALSE(sequence.geometry().HasPixels());
  ASSERT_EQ(sequence.frameCount(), 2u);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 10.5);
  const SequenceTransform* probe = FindTransform(sequence.frame(0), "ProbeToTracker");
  ASSERT_NE(probe, nullptr);
  EXPECT_EQ((*probe).matrix(0, 1), 2.0) << "row-major: the second number is row 0, column 1";
  EXPECT_EQ((*probe).matrix(1, 0), 5.0);
  EXPECT_EQ(sequence.frame(1).transforms.at(0).status, TransformStatus::kOutOfView);
  EXPECT_FALSE(sequence.frame(0).frameNumber.has_value());
  EXPECT_EQ(sequence.frame(0).imageStatus, ImageStatus::kNotRecorded);
}

TEST(SequenceReaderTest, KeepsOtherHeaderFieldsInFileOrder) {
  const Sequence sequence = Parse(TrackerOnly(kTwoFrames));
  ASSERT_EQ(sequence.headerFields().size(), 3u);
  EXPECT_EQ(sequence.headerFields()[0].name, "AnatomicalOrientation");
  EXPECT_EQ(sequence.headerFields()[1].name, "CenterOfRotation");
  EXPECT_EQ(sequence.headerFields()[1].value, "0 0 0");
  EXPECT_EQ(sequence.headerFields()[2].name, "UltrasoundImageOrientation");
  EXPECT_EQ(sequence.headerFields()[2].value, "XX");
}

TEST(SequenceReaderTest, AcceptsAnyIndexDigitCountAndAnyFieldOrder) {
  const Sequence sequence = Parse(
      TrackerOnly("Seq_Frame1_Timestamp = 2\n"
                  "Seq_Frame00000_ToolToTrackerTransformStatus = MISSING\n"
                  "Seq_Frame00000_Timestamp = 1\n"
                  "Seq_Frame0000000001_ToolToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
                  "Seq_Frame0_ToolToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"));
  ASSERT_EQ(sequence.frameCount(), 2u);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 1.0);
  EXPECT_EQ(sequence.frame(1).timestamp_s, 2.0);
  EXPECT_EQ(sequence.frame(0).transforms.at(0).status, TransformStatus::kMissing);
}

TEST(SequenceReaderTest, TransformWithoutStatusIsOk) {
  const Sequence sequence = Parse(
      TrackerOnly("Seq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
                  "Seq_Frame0000_Timestamp = 1\nSeq_Frame0001_Timestamp = 2\n"));
  EXPECT_EQ(sequence.frame(0).transforms.at(0).status, TransformStatus::kOk);
  EXPECT_TRUE(sequence.frame(1).transforms.empty());
}

TEST(SequenceReaderTest, KeepsNanMatrixOfAPoseThatIsNotValid) {
  const Sequence sequence = Parse(
      TrackerOnly("Seq_Frame0000_StylusToTrackerTransform = nan 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
                  "Seq_Frame0000_StylusToTrackerTransformStatus = INVALID\n"
                  "Seq_Frame0000_Timestamp = 1\nSeq_Frame0001_Timestamp = 2\n"));
  EXPECT_TRUE(std::isnan(sequence.frame(0).transforms.at(0).matrix(0, 0)));
  EXPECT_EQ(sequence.frame(0).transforms.at(0).status, TransformStatus::kInvalid);
}

TEST(SequenceReaderTest, ReadsPlusNumberFormsWindowsLineEndsAndPadding) {
  const Sequence sequence = Parse(
      "ObjectType = Image\r\nNDims = 3\r\nDimSize = 0 0 2              \r\n"
      "ElementType = MET_UCHAR\r\n"
      "Seq_Frame0000_ProbeToTrackerTransform = 1 -8.43482e-005 +2 0 0 1 0 0 0 0 1 0 -0 0 -0 1 \r\n"
      "Seq_Frame0000_ProbeToTrackerTransformStatus = TOOL_OK\r\n"
      "Seq_Frame0000_Timestamp = 345.627957\r\n"
      "Seq_Frame0001_Timestamp=345.7061\r\n"
      "ElementDataFile = LOCAL\r\n");
  const Eigen::Matrix4d& matrix = sequence.frame(0).transforms.at(0).matrix;
  EXPECT_EQ(matrix(0, 1), -8.43482e-5);
  EXPECT_EQ(matrix(0, 2), 2.0);
  EXPECT_TRUE(std::signbit(matrix(3, 0)));
  EXPECT_EQ(sequence.frame(0).timestamp_s, 345.627957);
  EXPECT_EQ(sequence.frame(1).timestamp_s, 345.7061);
}

TEST(SequenceReaderTest, PlusTrackerFileMayCarryPlaceholderBytes) {
  // PLUS's WaterTankBottomTranslationTrackerBuffer.igs.mha has DimSize = 0 0 5000 followed
  // by 5000 bytes: without pixels, whatever follows the header is not looked at.
  const Sequence sequence = Parse(TrackerOnly(kTwoFrames) + "\x01\x02");
  EXPECT_EQ(sequence.frameCount(), 2u);
}

TEST(SequenceReaderTest, ReadsImageStatusAndFrameFields) {
  std::string text = TrackerOnly(
      "Seq_Frame0000_FrameNumber = 332203\nSeq_Frame0000_Timestamp = 1\n"
      "Seq_Frame0000_UnfilteredTimestamp = 1.25\nSeq_Frame0000_ImageStatus = INVALID\n"
      "Seq_Frame0000_Status = custom\nSeq_Frame0000_Stylus = 1 0 0 1\n"
      "Seq_Frame0001_Timestamp = 2\nSeq_Frame0001_ImageStatus = OK\n");
  const Sequence sequence = Parse(text);
  const SequenceFrame& frame = sequence.frame(0);
  EXPECT_EQ(frame.frameNumber, 332203);
  EXPECT_EQ(frame.unfilteredTimestamp_s, 1.25);
  EXPECT_EQ(frame.imageStatus, ImageStatus::kInvalid);
  EXPECT_EQ(sequence.frame(1).imageStatus, ImageStatus::kOk);
  ASSERT_EQ(frame.fields.size(), 2u) << "in MetaIO, Status is a custom field";
  EXPECT_EQ(frame.fields[0].name, "Status");
  EXPECT_EQ(frame.fields[1].name, "Stylus");
  EXPECT_EQ(frame.fields[1].value, "1 0 0 1");
}

TEST(SequenceReaderTest, ReadsRgbSixteenBitPixels) {
  const std::string text =
      "ObjectType = Image\nNDims = 3\nDimSize = 2 1 2\nElementNumberOfChannels = 3\n"
      "ElementType = MET_USHORT\nSeq_Frame0000_Timestamp = 1\nSeq_Frame0001_Timestamp = 2\n"
      "ElementDataFile = LOCAL\n";
  std::string data;
  for (int i = 0; i < 12; ++i) data += {static_cast<char>(i), static_cast<char>(0x10)};
  const Sequence sequence = Parse(text + data);
  EXPECT_EQ(sequence.geometry().components, 3u);
  EXPECT_EQ(sequence.geometry().elementType, ElementType::kUInt16);
  ASSERT_EQ(sequence.pixels().size(), 24u);
  std::uint16_t value = 0;
  std::memcpy(&value, sequence.FramePixels(1) + 2, 2);
  EXPECT_EQ(value, 0x1007) << "little-endian element 1 of frame 1 (element 7 overall)";
}

TEST(SequenceReaderTest, ReadsPixelsFromASeparateRawOrCompressedFile) {
  TemporaryFolder folder;
  const Sequence expected = MakeTestSequence(GreyGeometry(5, 3), 4, 1);
  for (const bool compress : {false, true}) {
    const std::string bytes = FormatSequence(expected, SequenceFormat::kMetaImage, {compress});
    const std::string local = "ElementDataFile = LOCAL\n";
    const std::size_t dataStart = bytes.find(local) + local.size();
    const std::string dataName = compress ? "rec.igs.zraw" : "rec.igs.raw";
    WriteFileBytes(folder.Path("rec.igs.mha"), bytes.substr(0, dataStart - local.size()) +
                                                   "ElementDataFile = " + dataName + "\n");
    WriteFileBytes(folder.Path(dataName), bytes.substr(dataStart));
    EXPECT_TRUE(SameSequence(expected, ReadSequence(folder.Path("rec.igs.mha"))));
  }
}

constexpr std::string_view kDetachedNrrd =
    "NRRD0005\n"
    "# a comment\n"
    "dimension: 3\n"
    "type: unsigned char\n"
    "encoding: raw\n"
    "kinds: domain domain list\n"
    "sizes: 2 1 2\n"
    "space dimension: 3\n"
    "space directions: (0,2,0) (3,0,0) none\n"
    "space origin: (1,2,3)\n"
    "data file: rec.raw\n"
    "ultrasound image orientation:=MF\n"
    "Seq_Frame0000_Timestamp:=1\n"
    "Seq_Frame0000_Status:=OK\n"
    "Seq_Frame0001_Timestamp:=2\n";

TEST(SequenceReaderTest, ReadsNrrdGeometryAndDetachedDataFile) {
  TemporaryFolder folder;
  WriteFileBytes(folder.Path("rec.igs.nrrd"), kDetachedNrrd);
  WriteFileBytes(folder.Path("rec.raw"), "abcd");
  const Sequence sequence = ReadSequence(folder.Path("rec.igs.nrrd"));
  const ImageGeometry& geometry = sequence.geometry();
  EXPECT_EQ(geometry.spacing, Eigen::Vector3d(2, 3, 1));
  EXPECT_EQ(geometry.direction.col(0), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(geometry.direction.col(1), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(geometry.origin, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(std::string(sequence.pixels().begin(), sequence.pixels().end()), "abcd");
  EXPECT_EQ(sequence.frame(0).imageStatus, ImageStatus::kOk) << "NRRD calls it Status";
  ASSERT_EQ(sequence.headerFields().size(), 1u);
  EXPECT_EQ(sequence.headerFields()[0].name, "UltrasoundImageOrientation");
  EXPECT_EQ(sequence.headerFields()[0].value, "MF");
}

TEST(SequenceReaderTest, ParseAsksTheLoaderForDataFilesOrRefuses) {
  const auto loader = [](const std::string& name) {
    EXPECT_EQ(name, "rec.raw");
    return std::string("wxyz");
  };
  EXPECT_EQ(ParseSequence(kDetachedNrrd, "mem", loader).pixels().back(), 'z');
  try {
    ParseSequence(kDetachedNrrd, "mem.igs.nrrd");
    FAIL() << "read without its data file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("rec.raw"), std::string::npos) << error.what();
  }
}

TEST(SequenceReaderTest, ReadsNrrdRgbWithAComponentAxis) {
  const std::string text =
      "NRRD0004\ndimension: 4\ntype: uint8\nencoding: raw\nkinds: RGB-color domain domain list\n"
      "sizes: 3 2 1 1\nspace dimension: 2\nspace directions: none (1,0) (0,1) none\n"
      "Seq_Frame0000_Timestamp:=1\n\nabcdef";
  const Sequence sequence = ParseSequence(text, "rgb.nrrd");
  EXPECT_EQ(sequence.geometry().components, 3u);
  EXPECT_EQ(sequence.geometry().width, 2u);
  EXPECT_EQ(sequence.pixels().size(), 6u);
}

TEST(SequenceReaderTest, TellsFormatsApartByContent) {
  TemporaryFolder folder;
  const Sequence expected = MakeTestSequence(GreyGeometry(3, 2), 2, 2);
  WriteFileBytes(folder.Path("misnamed.mha"), FormatSequence(expected, SequenceFormat::kNrrd));
  EXPECT_TRUE(SameSequence(expected, ReadSequence(folder.Path("misnamed.mha"))));
}

TEST(SequenceReaderTest, ReadsAHeaderLargerThanOneReadChunk) {
  TemporaryFolder folder;
  const Sequence expected = MakeTestSequence(GreyGeometry(1, 1), 3000, 3);
  const std::string bytes = FormatSequence(expected, SequenceFormat::kMetaImage);
  ASSERT_GT(bytes.size(), 2u << 20);
  WriteFileBytes(folder.Path("long.igs.mha"), bytes);
  EXPECT_TRUE(SameSequence(expected, ReadSequence(folder.Path("long.igs.mha"))));
}

}  // namespace
}  // namespace emtrust
