// Malformed input of every kind must give an InputError that names the file, the line or
// field, and what was expected; never a crash or another exception.
#include <gtest/gtest.h>

#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "SequenceTestSupport.h"

namespace emtrust {
namespace {

using testing::GreyGeometry;
using testing::MakeTestSequence;
using testing::ReadFailsWith;
using testing::ReadFileBytes;
using testing::ReplacedOnce;
using testing::TemporaryFolder;
using testing::WriteFileBytes;

constexpr std::string_view kLocal = "ElementDataFile = LOCAL\n";

class CorruptSequenceTest : public ::testing::Test {
 protected:
  CorruptSequenceTest() : sequence_(MakeTestSequence(GreyGeometry(5, 3), 4, 7)) {}

  // The bytes of a good file, 5 x 3 pixels x 4 frames.
  std::string Good(SequenceFormat format, bool compress = false) const {
    return FormatSequence(sequence_, format, {compress});
  }
  // Writes `bytes` to a file called `name` in the temporary folder; returns its path.
  std::string Variant(std::string_view name, std::string_view bytes) const {
    const std::string path = folder_.Path(name);
    WriteFileBytes(path, bytes);
    return path;
  }
  std::string MetaVariant(std::string_view from, std::string_view to) const {
    return Variant("variant.igs.mha", ReplacedOnce(Good(SequenceFormat::kMetaImage), from, to));
  }
  std::string NrrdVariant(std::string_view from, std::string_view to) const {
    return Variant("variant.igs.nrrd", ReplacedOnce(Good(SequenceFormat::kNrrd), from, to));
  }
  // A tracker-only MetaIO file with the given frame lines.
  std::string TrackerOnly(std::size_t frameCount, std::string_view frames) const {
    return Variant("tracker.igs.mha",
                   "ObjectType = Image\nNDims = 3\nDimSize = 0 0 " + std::to_string(frameCount) +
                       "\nElementType = MET_UCHAR\n" + std::string(frames) + std::string(kLocal));
  }

  TemporaryFolder folder_;
  Sequence sequence_;
};

TEST_F(CorruptSequenceTest, EveryTruncationFailsNamingTheFile) {
  for (const SequenceFormat format : {SequenceFormat::kMetaImage, SequenceFormat::kNrrd}) {
    for (const bool compress : {false, true}) {
      const std::string good = Good(format, compress);
      for (std::size_t cut = 0; cut + 1 < good.size(); cut += 1 + good.size() / 37) {
        const std::string path = Variant("cut.igs.mha", good.substr(0, cut));
        EXPECT_TRUE(ReadFailsWith(path, {"expected"})) << "cut at " << cut;
      }
      const std::string path = Variant("cut.igs.mha", good.substr(0, good.size() - 1));
      EXPECT_TRUE(ReadFailsWith(path, {"pixel data"})) << "last byte cut";
    }
  }
}

TEST_F(CorruptSequenceTest, DimSizeMustMatchFieldsAndData) {
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 5 3 5"),
                            {"frame 4", "fields for every frame 0..4", "none for this frame"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 6 3 4"),
                            {"pixel data", "expected 72 bytes", "got 60 bytes", "truncated"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 4 3 4"),
                            {"pixel data", "more data than the sizes say"}));
  EXPECT_TRUE(
      ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 5 3 999"), {"DimSize", "at most"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 5 3"), {"DimSize", "3 non"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("sizes: 5 3 4", "sizes: 5 4 4"), {"pixel data", "sizes"}));
}

TEST_F(CorruptSequenceTest, NegativeOrOverflowingSizesAreRefused) {
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = -5 3 4"),
                            {"line 8: DimSize", "non-negative integers", "'-5 3 4'"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 4294967296 4294967296 4"),
                            {"DimSize", "fits in 63 bits"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 5 3 99999999999999999999"),
                            {"DimSize"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("sizes: 5 3 4", "sizes: 5 -3 4"), {"sizes"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("DimSize = 5 3 4", "DimSize = 0 3 4"),
                            {"both 0 (tracker only) or both positive"}));
}

TEST_F(CorruptSequenceTest, MissingElementDataFileIsNamed) {
  const std::string good = Good(SequenceFormat::kMetaImage);
  const std::string path = Variant("no-edf.igs.mha", good.substr(0, good.find(kLocal)));
  EXPECT_TRUE(ReadFailsWith(path, {"ElementDataFile", "the end of the file"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant(kLocal, "ElementDataFile = LIST\n"), {"file lists"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant(kLocal, "ElementDataFile = gone.raw\n"),
                            {"data file", "gone.raw", "No such file"}));
}

TEST_F(CorruptSequenceTest, MatrixMustHoldSixteenNumbers) {
  const std::string good = Good(SequenceFormat::kMetaImage);
  const std::size_t at = good.find("Seq_Frame0002_ProbeToTrackerTransform = ") + 40;
  std::string text = good;
  text.replace(at, good.find(' ', at) - at, "abc");
  EXPECT_TRUE(ReadFailsWith(Variant("abc.igs.mha", text), {"Seq_Frame0002_ProbeToTrackerTransform",
                                                           "16 numbers", "'abc' as number 1"}));
  text = good;
  text.erase(at, good.find(' ', at) + 1 - at);
  EXPECT_TRUE(ReadFailsWith(Variant("short.igs.mha", text), {"got 15 numbers"}));
  text = good;
  text.insert(at, "1 ");
  EXPECT_TRUE(ReadFailsWith(Variant("long.igs.mha", text), {"got 17 numbers"}));
}

TEST_F(CorruptSequenceTest, NanMatrixIsAnErrorOnlyWhenTheStatusIsValid) {
  const std::string good = Good(SequenceFormat::kMetaImage);
  const std::size_t at = good.find("Seq_Frame0001_ProbeToTrackerTransform = ") + 40;
  std::string text = good;
  text.replace(at, good.find(' ', at) - at, "nan");
  EXPECT_TRUE(ReadFailsWith(Variant("nan.igs.mha", text),
                            {"line ", "Seq_Frame0001_ProbeToTrackerTransform", "finite numbers",
                             "status is OK", "NaN or inf"}));
  text = ReplacedOnce(text, "Seq_Frame0001_ProbeToTrackerTransformStatus = OK",
                      "Seq_Frame0001_ProbeToTrackerTransformStatus = MISSING");
  EXPECT_NO_THROW(ReadSequence(Variant("nan-missing.igs.mha", text)));
}

TEST_F(CorruptSequenceTest, FrameFieldsAreChecked) {
  const std::string matrix = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(3,
                                "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_FrameNumber = 1\n"
                                "Seq_Frame0002_Timestamp = 3\nSeq_Frame0002_FrameNumber = 3\n"),
                    {"frame 1", "none for this frame"}));
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0003_Timestamp = 3\n"),
                    {"line 6: Seq_Frame0003_Timestamp", "frame index below 1"}));
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_Timestamp = 2\n"),
                    {"Seq_Frame0000_Timestamp", "one such field per frame"}));
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = inf\n"), {"finite time", "'inf'"}));
  EXPECT_TRUE(ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 12:00\n"), {"'12:00'"}));
  EXPECT_TRUE(ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_FrameNumber = 1\n"),
                            {"frame 0", "a Timestamp field"}));
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_FrameNumber = -1\n"),
                    {"FrameNumber", "non-negative integer"}));
  EXPECT_TRUE(ReadFailsWith(
      TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_ImageStatus = MAYBE\n"),
      {"OK or INVALID"}));
  EXPECT_TRUE(ReadFailsWith(
      TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_ToolToTrackerTransform = " +
                         matrix + "\nSeq_Frame0000_ToolToTrackerTransformStatus = MAYBE\n"),
      {"ToolToTrackerTransformStatus", "a transform status", "'MAYBE'"}));
  EXPECT_TRUE(ReadFailsWith(
      TrackerOnly(1,
                  "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_ToolToTrackerTransformStatus = OK\n"),
      {"frame 0: ToolToTrackerTransformStatus", "ToolToTrackerTransform matrix"}));
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_FrameX_Timestamp = 1\n"),
                    {"Seq_FrameX_Timestamp", "Seq_Frame<index>_<name>"}));
  EXPECT_TRUE(ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_ = 1\n"),
                            {"Seq_Frame<index>_<name>"}));
  // Found by the fuzzer: the writer could not give such a name back.
  EXPECT_TRUE(
      ReadFailsWith(TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\nSeq_Frame0000_ Name = 1\n"),
                    {"Seq_Frame<index>_<name>"}));
}

TEST_F(CorruptSequenceTest, HeaderLinesAreChecked) {
  EXPECT_TRUE(ReadFailsWith(MetaVariant("NDims = 3", "NDims = 4"), {"NDims", "expected 3"}));
  EXPECT_TRUE(
      ReadFailsWith(MetaVariant("ObjectType = Image", "ObjectType = Mesh"), {"ObjectType"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("ObjectType = Image\n", ""), {"ObjectType", "none"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("BinaryData = True", "BinaryData = False"),
                            {"text pixel data is not supported"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("ElementType = MET_UCHAR", "ElementType = MET_FOO"),
                            {"line 11: ElementType", "MET_UCHAR", "'MET_FOO'"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("ElementType = MET_UCHAR", "ElementType = MET_OTHER"),
                            {"ElementType"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("CompressedData = False", "CompressedData = Maybe"),
                            {"CompressedData", "True or False"}));
  EXPECT_TRUE(
      ReadFailsWith(MetaVariant("Offset = 0 0 0", "Offset = 0 0"), {"Offset", "3 numbers"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("ElementSpacing = 1 1 1", "ElementSpacing = 1 nan 1"),
                            {"ElementSpacing", "finite"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("Kinds = domain domain list", "Kinds = list domain domain"),
                            {"Kinds"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("Kinds = domain domain list\n", "Kinds = a\nKinds = b\n"),
                            {"Kinds", "also on line"}));
  EXPECT_TRUE(ReadFailsWith(MetaVariant("AnatomicalOrientation = RAI\n", "not a field\n"),
                            {"line 3", "'Name = Value'"}));
  EXPECT_TRUE(
      ReadFailsWith(MetaVariant("NDims = 3\n", "NDims = 3\nHeaderSize = -1\n"), {"HeaderSize"}));
  EXPECT_TRUE(
      ReadFailsWith(MetaVariant("UltrasoundImageType = BRIGHTNESS\n",
                                "UltrasoundImageType = BRIGHTNESS\nUltrasoundImageType = RF\n"),
                    {"UltrasoundImageType", "one field of this name"}));
}

TEST_F(CorruptSequenceTest, WideElementsMustBeLittleEndian) {
  const std::string path = TrackerOnly(1, "Seq_Frame0000_Timestamp = 1\n");
  std::string text = ReplacedOnce(ReadFileBytes(path), "DimSize = 0 0 1", "DimSize = 1 1 1");
  text = ReplacedOnce(text, "MET_UCHAR", "MET_USHORT\nBinaryDataByteOrderMSB = True");
  EXPECT_TRUE(
      ReadFailsWith(Variant("msb.igs.mha", text + "ab"), {"big-endian data is not supported"}));
}

TEST_F(CorruptSequenceTest, NrrdHeaderIsChecked) {
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("NRRD0004", "NRRD0009"), {"line 1", "NRRD magic"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("encoding: raw", "encoding: bz2"), {"encoding", "'bz2'"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("endian: little", "endian: big\nfoo: bar"),
                            {"'foo'", "NRRD field"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("kinds: domain domain list\n", ""), {"kinds", "none"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("kinds: domain domain list", "kinds: domain list domain"),
                            {"kinds", "domain domain list"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("type: uint8", "type: quaternion"), {"type", "uint8"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("dimension: 3", "dimension: 5"), {"dimension"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("space origin: (0,0)", "space origin: (0,0"),
                            {"space origin", "(x,y)"}));
  EXPECT_TRUE(ReadFailsWith(
      NrrdVariant("space directions: (1,0) (0,1) none", "space directions: (0,0) (0,1) none"),
      {"non-zero axis vectors"}));
  EXPECT_TRUE(
      ReadFailsWith(NrrdVariant("endian: little", "endian: little\nbyte skip: 5"), {"byte skip"}));
  EXPECT_TRUE(ReadFailsWith(NrrdVariant("Seq_Frame0000_Timestamp:=", "Seq_Frame0000_Timestamp: "),
                            {"NRRD field"}));
}

TEST_F(CorruptSequenceTest, CorruptOrTrailingDataIsRefused) {
  std::string text = Good(SequenceFormat::kMetaImage, true);
  text[text.size() - 20] ^= 0x55;
  text[text.size() - 21] ^= 0x55;
  EXPECT_TRUE(ReadFailsWith(Variant("flipped.igs.mha", text), {"pixel data"}));
  EXPECT_TRUE(ReadFailsWith(Variant("trailing.igs.mha", Good(SequenceFormat::kMetaImage) + "x"),
                            {"more data than the sizes say"}));
  EXPECT_TRUE(
      ReadFailsWith(Variant("trailing.igs.mha", Good(SequenceFormat::kMetaImage, true) + "x"),
                    {"CompressedDataSize"}));
  EXPECT_TRUE(ReadFailsWith(Variant("trailing.igs.nrrd", Good(SequenceFormat::kNrrd, true) + "x"),
                            {"after its end"}));
}

TEST_F(CorruptSequenceTest, MissingEmptyAndGarbageFilesAreRefused) {
  EXPECT_TRUE(ReadFailsWith(folder_.Path("absent.igs.mha"), {"readable file"}));
  EXPECT_TRUE(ReadFailsWith(Variant("empty.igs.mha", ""), {"ElementDataFile"}));
  std::string garbage;
  for (int i = 0; i < 5000; ++i) garbage.push_back(static_cast<char>((i * 7919) % 251));
  EXPECT_TRUE(ReadFailsWith(Variant("garbage.igs.mha", garbage), {"expected"}));
  EXPECT_TRUE(ReadFailsWith(Variant("garbage.igs.nrrd", "NRRD0004\n" + garbage), {"expected"}));
}

}  // namespace
}  // namespace emtrust
