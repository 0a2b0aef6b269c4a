#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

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

Sequence RoundTrip(const Sequence& sequence, SequenceFormat format, bool compress) {
  return ParseSequence(FormatSequence(sequence, format, {compress}), "round trip");
}

std::vector<ImageGeometry> Geometries() {
  ImageGeometry rgb = GreyGeometry(3, 2);
  rgb.components = 3;
  ImageGeometry wide = GreyGeometry(4, 3);
  wide.elementType = ElementType::kInt16;
  ImageGeometry real = GreyGeometry(2, 2);
  real.elementType = ElementType::kFloat64;
  ImageGeometry placed = GreyGeometry(7, 5);
  placed.spacing = Eigen::Vector3d(0.2, 0.3, 1.0);
  placed.origin = Eigen::Vector3d(-12.5, 3.25, 0.0);
  return {GreyGeometry(7, 5), rgb, wide, real, placed, ImageGeometry()};
}

TEST(SequenceWriterTest, RoundTripIsBitExactInBothFormats) {
  for (const ImageGeometry& geometry : Geometries()) {
    const Sequence sequence = MakeTestSequence(geometry, 6, 11);
    for (const SequenceFormat format : {SequenceFormat::kMetaImage, SequenceFormat::kNrrd}) {
      for (const bool compress : {false, true}) {
        EXPECT_TRUE(SameSequence(sequence, RoundTrip(sequence, format, compress)))
            << geometry.width << "x" << geometry.height << "x" << geometry.components << " format "
            << static_cast<int>(format) << " compress " << compress;
      }
    }
  }
}

TEST(SequenceWriterTest, ExtremeNumbersComeBackBitForBit) {
  Sequence sequence = MakeTestSequence(ImageGeometry(), 1, 12);
  Eigen::Matrix4d& matrix = sequence.frame(0).transforms.at(0).matrix;
  matrix(0, 0) = std::numeric_limits<double>::denorm_min();
  matrix(0, 1) = std::numeric_limits<double>::max();
  matrix(0, 2) = -0.0;
  matrix(0, 3) = 0.1 + 0.2;
  matrix(1, 0) = -std::numeric_limits<double>::min();
  sequence.frame(0).timestamp_s = 1e-300;
  sequence.frame(0).unfilteredTimestamp_s = 123456789.123456789;
  for (const SequenceFormat format : {SequenceFormat::kMetaImage, SequenceFormat::kNrrd}) {
    EXPECT_TRUE(SameSequence(sequence, RoundTrip(sequence, format, false)));
  }
}

TEST(SequenceWriterTest, WriteSequenceReplacesTheFileWhole) {
  TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(8, 6), 5, 13);
  for (const std::string name : {"rec.igs.mha", "rec.igs.nrrd"}) {
    const std::string path = folder.Path(name);
    WriteSequence(path, MakeTestSequence(GreyGeometry(2, 2), 1, 1));
    WriteSequence(path, sequence, {true});
    EXPECT_TRUE(SameSequence(sequence, ReadSequence(path)));
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  }
  EXPECT_THROW(WriteSequence(folder.Path("rec.png"), sequence), std::invalid_argument);
}

// One frame with a field of each kind, its custom field sorting before FrameNumber.
Sequence SmallSequence() {
  Sequence sequence(GreyGeometry(2, 1));
  sequence.headerFields() = {{"Operator", "me"},
                             {"UltrasoundImageType", "BRIGHTNESS"},
                             {"UltrasoundImageOrientation", "MF"}};
  SequenceFrame frame;
  frame.timestamp_s = 1.5;
  frame.unfilteredTimestamp_s = 1.25;
  frame.frameNumber = 7;
  Eigen::Matrix4d probe = Eigen::Matrix4d::Identity();
  probe(0, 3) = 0.1;
  frame.transforms.push_back({"ProbeToTracker", probe, TransformStatus::kOk});
  frame.imageStatus = ImageStatus::kOk;
  frame.fields.push_back({"Aardvark", "x"});
  const std::uint8_t pixels[2] = {'p', 'q'};
  sequence.AddFrame(frame, pixels);
  return sequence;
}

constexpr std::string_view kFrameLines =
    "Seq_Frame0000_Aardvark{}x\n"
    "Seq_Frame0000_FrameNumber{}7\n"
    "Seq_Frame0000_ProbeToTrackerTransform{}1 0 0 0.1 0 1 0 0 0 0 1 0 0 0 0 1\n"
    "Seq_Frame0000_ProbeToTrackerTransformStatus{}OK\n"
    "Seq_Frame0000_Timestamp{}1.5\n"
    "Seq_Frame0000_UnfilteredTimestamp{}1.25\n";

std::string FrameLines(std::string_view separator) {
  std::string lines(kFrameLines);
  for (std::size_t at = lines.find("{}"); at != std::string::npos; at = lines.find("{}")) {
    lines.replace(at, 2, separator);
  }
  return lines;
}

TEST(SequenceWriterTest, WritesTheMetaHeaderAsPlusDoes) {
  const std::string expected =
      "ObjectType = Image\n"
      "NDims = 3\n"
      "AnatomicalOrientation = RAI\n"
      "BinaryData = True\n"
      "BinaryDataByteOrderMSB = False\n"
      "CenterOfRotation = 0 0 0\n"
      "CompressedData = False\n"
      "DimSize = 2 1 1\n"
      "Kinds = domain domain list\n"
      "ElementSpacing = 1 1 1\n"
      "ElementType = MET_UCHAR\n"
      "Offset = 0 0 0\n"
      "TransformMatrix = 1 0 0 0 1 0 0 0 1\n"
      "UltrasoundImageOrientation = MF\n"
      "UltrasoundImageType = BRIGHTNESS\n"
      "Operator = me\n" +
      FrameLines(" = ") +
      "Seq_Frame0000_ImageStatus = OK\n"
      "ElementDataFile = LOCAL\n"
      "pq";
  EXPECT_EQ(FormatSequence(SmallSequence(), SequenceFormat::kMetaImage), expected);
}

TEST(SequenceWriterTest, WritesTheNrrdHeaderAsPlusDoes) {
  const std::string expected =
      "NRRD0004\n"
      "# Complete NRRD file format specification at:\n"
      "# http://teem.sourceforge.net/nrrd/format.html\n"
      "dimension: 3\n"
      "encoding: raw\n"
      "endian: little\n"
      "kinds: domain domain list\n"
      "sizes: 2 1 1\n"
      "space dimension: 2\n"
      "space directions: (1,0) (0,1) none\n"
      "space origin: (0,0)\n"
      "type: uint8\n"
      "ultrasound image orientation:=MF\n"
      "ultrasound image type:=BRIGHTNESS\n"
      "Operator:=me\n" +
      FrameLines(":=") +
      "Seq_Frame0000_Status:=OK\n"
      "\n"
      "pq";
  EXPECT_EQ(FormatSequence(SmallSequence(), SequenceFormat::kNrrd), expected);
}

TEST(SequenceWriterTest, CompressedMetaFileStatesItsCompressedSize) {
  const Sequence sequence = MakeTestSequence(GreyGeometry(40, 30), 3, 14);
  const std::string bytes = FormatSequence(sequence, SequenceFormat::kMetaImage, {true});
  const std::string local = "ElementDataFile = LOCAL\n";
  const std::size_t dataSize = bytes.size() - (bytes.find(local) + local.size());
  EXPECT_NE(bytes.find("CompressedData = True\nCompressedDataSize = " + std::to_string(dataSize) +
                       "\nDimSize = 40 30 3\n"),
            std::string::npos);
  EXPECT_NE(FormatSequence(sequence, SequenceFormat::kNrrd, {true}).find("encoding: gz\n"),
            std::string::npos);
}

TEST(SequenceWriterTest, TrackerOnlyFilesHaveZeroSizesAndNoData) {
  const Sequence sequence = MakeTestSequence(ImageGeometry(), 3, 15);
  const std::string meta = FormatSequence(sequence, SequenceFormat::kMetaImage, {true});
  EXPECT_NE(meta.find("CompressedData = False\nDimSize = 0 0 3\n"), std::string::npos);
  EXPECT_EQ(meta.substr(meta.size() - 24), "ElementDataFile = LOCAL\n");
  const std::string nrrd = FormatSequence(sequence, SequenceFormat::kNrrd);
  EXPECT_NE(nrrd.find("sizes: 0 0 3\n"), std::string::npos);
  EXPECT_EQ(nrrd.substr(nrrd.size() - 2), "\n\n");
}

TEST(SequenceWriterTest, TransformsAndFieldsComeBackInPlusOrder) {
  Sequence sequence;
  SequenceFrame frame;
  frame.fields = {{"Zebra", "1"}, {"Apple", "2"}};
  frame.transforms.push_back(
      {"StylusToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  frame.transforms.push_back({"ProbeToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  sequence.AddFrame(frame);
  const Sequence back = RoundTrip(sequence, SequenceFormat::kMetaImage, false);
  EXPECT_EQ(back.TransformNames(), (std::vector<std::string>{"ProbeToTracker", "StylusToTracker"}));
  EXPECT_EQ(back.frame(0).fields.at(0).name, "Apple");
  EXPECT_EQ(back.frame(0).fields.at(1).name, "Zebra");
}

TEST(SequenceWriterTest, FrameIndexGrowsPastFourDigits) {
  Sequence sequence;
  sequence.Reserve(10001);
  for (int i = 0; i < 10001; ++i) sequence.AddFrame({});
  const std::string bytes = FormatSequence(sequence, SequenceFormat::kMetaImage);
  EXPECT_NE(bytes.find("\nSeq_Frame0042_Timestamp = 0\n"), std::string::npos);
  EXPECT_NE(bytes.find("\nSeq_Frame10000_Timestamp = 0\n"), std::string::npos);
  EXPECT_EQ(ParseSequence(bytes, "long").frameCount(), 10001u);
}

TEST(SequenceWriterTest, RefusesWhatWouldNotReadBackUnchanged) {
  const auto refused = [](const std::function<void(Sequence&)>& spoil, SequenceFormat format) {
    Sequence sequence = MakeTestSequence(GreyGeometry(2, 2), 2, 16);
    spoil(sequence);
    try {
      FormatSequence(sequence, format);
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  const auto meta = SequenceFormat::kMetaImage;
  const auto nrrd = SequenceFormat::kNrrd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(refused([&](Sequence& s) { s.frame(1).transforms[0].matrix(2, 2) = nan; }, meta));
  EXPECT_TRUE(refused([&](Sequence& s) { s.frame(0).timestamp_s = nan; }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).frameNumber = -3; }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).transforms[0].name = ""; }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).transforms[0].name = "A=B"; }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).transforms[1].name = "ProbeToTracker"; }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).fields.push_back({"Timestamp", "1"}); }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).fields.push_back({"XTransform", "1"}); }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).fields.push_back({"Status", "1"}); }, nrrd));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).fields.push_back({"Note", "a\nb"}); }, meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.frame(0).fields.push_back({"Note", " padded"}); }, meta));
  EXPECT_TRUE(refused(
      [](Sequence& s) {
        s.frame(0).fields.push_back({"Comment", "twice"});
      },
      meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.headerFields().push_back({"DimSize", "1 1 1"}); }, meta));
  EXPECT_TRUE(refused(
      [](Sequence& s) {
        s.headerFields().push_back({"Seq_Frame0_X", "1"});
      },
      meta));
  EXPECT_TRUE(refused([](Sequence& s) { s.headerFields().push_back({"a:=b", "1"}); }, nrrd));
  EXPECT_TRUE(refused(
      [](Sequence& s) {
        s.headerFields().push_back({"ultrasound image type", "B"});
      },
      nrrd));
  EXPECT_FALSE(refused([](Sequence& s) { s.frame(0).fields.push_back({"Status", "1"}); }, meta));
  EXPECT_FALSE(refused([&](Sequence& s) { s.frame(1).transforms[2].matrix(2, 2) = nan; }, meta))
      << "a pose that is not valid may hold NaN";
}

TEST(SequenceWriterTest, NrrdKeepsTiltedGeometryToRounding) {
  ImageGeometry geometry = GreyGeometry(3, 2);
  geometry.spacing = Eigen::Vector3d(0.25, 0.5, 1.0);
  geometry.direction = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  geometry.origin = Eigen::Vector3d(1, 2, 3);
  const Sequence sequence = MakeTestSequence(geometry, 2, 17);
  EXPECT_TRUE(SameSequence(sequence, RoundTrip(sequence, SequenceFormat::kMetaImage, false)));
  const ImageGeometry back = RoundTrip(sequence, SequenceFormat::kNrrd, false).geometry();
  EXPECT_TRUE(back.spacing.isApprox(geometry.spacing, 1e-15));
  EXPECT_TRUE(back.origin == geometry.origin);
  EXPECT_TRUE(back.direction.leftCols<2>().isApprox(geometry.direction.leftCols<2>(), 1e-15));
}

}  // namespace
}  // namespace emtrust
