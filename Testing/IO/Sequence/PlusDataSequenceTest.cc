// The real PLUS recordings (PlusLibData): every one is read and checked against values taken
// from the file text, written back in PLUS's layout, and read again unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "SequenceTestSupport.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

using testing::ReadFailsWith;
using testing::ReadFileBytes;
using testing::SameSequence;
using testing::TemporaryFolder;
using testing::WriteFileBytes;

const std::vector<std::string>& PlusSequenceFiles() {
  static const std::vector<std::string> files{
      "NwirePhantomFreehand.igs.mha",
      "NwirePhantomFreehand.igs.nrrd",
      "TransformInterpolationTest.igs.mha",
      "WaterTankBottomTranslationTrackerBuffer.igs.mha",
      "WaterTankBottomTranslationTrackerBuffer-trimmed.igs.mha",
      "WaterTankBottomTranslationVideoBuffer.igs.mha",
      "fCal_Test_Calibration_3NWires.igs.mha"};
  return files;
}

const SequenceTransform& Transform(const Sequence& sequence, std::size_t frame,
                                   std::string_view name) {
  const SequenceTransform* transform = FindTransform(sequence.frame(frame), name);
  if (transform == nullptr) throw std::runtime_error("no transform " + std::string(name));
  return *transform;
}

std::uint64_t PixelSum(const Sequence& sequence, std::size_t frame) {
  const std::uint8_t* pixels = sequence.FramePixels(frame);
  return std::accumulate(pixels, pixels + sequence.geometry().FrameBytes(), std::uint64_t{0});
}

std::uint64_t PixelSum(const Sequence& sequence) {
  return std::accumulate(sequence.pixels().begin(), sequence.pixels().end(), std::uint64_t{0});
}

std::string HeaderValue(const Sequence& sequence, std::string_view name) {
  const std::string* value = FindField(sequence.headerFields(), name);
  return value != nullptr ? *value : "<none>";
}

void ExpectNwirePhantomFreehand(const Sequence& sequence) {
  ASSERT_EQ(sequence.frameCount(), 97u);
  EXPECT_EQ(sequence.geometry().width, 820u);
  EXPECT_EQ(sequence.geometry().height, 616u);
  EXPECT_EQ(sequence.geometry().components, 1u);
  EXPECT_EQ(sequence.geometry().elementType, ElementType::kUInt8);
  EXPECT_EQ(sequence.TransformNames(),
            (std::vector<std::string>{"ProbeToTracker", "ReferenceToTracker", "StylusToTracker"}));
  EXPECT_EQ(sequence.frame(0).timestamp_s, 345.627957);
  EXPECT_EQ(sequence.frame(96).timestamp_s, 355.783014);
  EXPECT_EQ(Transform(sequence, 0, "ProbeToTracker").matrix(0, 3), -190.886);
  EXPECT_EQ(Transform(sequence, 50, "ProbeToTracker").matrix(2, 3), -1951.85);
  EXPECT_EQ(Transform(sequence, 0, "StylusToTracker").matrix(0, 1), -8.43482e-5);
  EXPECT_EQ(Transform(sequence, 0, "StylusToTracker").status, TransformStatus::kInvalid);
  EXPECT_EQ(Transform(sequence, 0, "ReferenceToTracker").status, TransformStatus::kOk);
  EXPECT_EQ(sequence.frame(0).imageStatus, ImageStatus::kOk);
  EXPECT_EQ(HeaderValue(sequence, "UltrasoundImageOrientation"), "MFA");
  EXPECT_EQ(PixelSum(sequence), 22087109u);
  EXPECT_EQ(PixelSum(sequence, 50), 175383u);
}

TEST(PlusDataSequenceTest, NwirePhantomFreehandMha) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "NwirePhantomFreehand.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ExpectNwirePhantomFreehand(sequence);
  EXPECT_EQ(HeaderValue(sequence, "AnatomicalOrientation"), "RAI");
}

TEST(PlusDataSequenceTest, NwirePhantomFreehandNrrd) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "NwirePhantomFreehand.igs.nrrd");
  const Sequence sequence = ReadSequence(path);
  ExpectNwirePhantomFreehand(sequence);
  EXPECT_EQ(HeaderValue(sequence, "UltrasoundImageType"), "BRIGHTNESS");
}

TEST(PlusDataSequenceTest, MhaAndNrrdOfTheSameRecordingAgree) {
  EMTRUST_REQUIRE_PLUS_DATA(mhaPath, "NwirePhantomFreehand.igs.mha");
  EMTRUST_REQUIRE_PLUS_DATA(nrrdPath, "NwirePhantomFreehand.igs.nrrd");
  const Sequence mha = ReadSequence(mhaPath);
  Sequence nrrd = ReadSequence(nrrdPath);
  EXPECT_EQ(HeaderValue(nrrd, "UltrasoundImageOrientation"),
            HeaderValue(mha, "UltrasoundImageOrientation"));
  nrrd.headerFields() =
      mha.headerFields();  // the NRRD has UltrasoundImageType, the MetaIO file not
  EXPECT_TRUE(SameSequence(mha, nrrd));
}

TEST(PlusDataSequenceTest, TransformInterpolationTest) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "TransformInterpolationTest.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), 500u);
  EXPECT_EQ(sequence.geometry().width, 1u);
  EXPECT_EQ(sequence.geometry().height, 1u);
  const SequenceFrame& first = sequence.frame(0);
  EXPECT_EQ(first.frameNumber, 3);
  EXPECT_EQ(first.timestamp_s, 1898165.1);
  EXPECT_EQ(first.unfilteredTimestamp_s, 1898165.1);
  EXPECT_EQ(sequence.frame(499).timestamp_s, 1898175.172497);
  EXPECT_EQ(Transform(sequence, 0, "ProbeToTracker").matrix(0, 0), 0.97524);
  EXPECT_EQ(Transform(sequence, 0, "ReferenceToTracker").status, TransformStatus::kOk)
      << "written without a status field";
  EXPECT_EQ(Transform(sequence, 7, "ProbeToTracker").status, TransformStatus::kInvalid);
  ASSERT_NE(FindField(first.fields, "Stylus"), nullptr) << "16 numbers without a Transform suffix";
  EXPECT_EQ(*FindField(first.fields, "Stylus"), "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
  EXPECT_EQ(PixelSum(sequence), 63720u);
  EXPECT_EQ(sequence.pixels()[0], 112);
}

// Its reading time is in emtrust_sequence_benchmark: timings are not for tests.
TEST(PlusDataSequenceTest, WaterTankTrackerBuffer) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), 5000u);
  EXPECT_FALSE(sequence.geometry().HasPixels());
  EXPECT_TRUE(sequence.pixels().empty());
  EXPECT_EQ(sequence.frame(0).frameNumber, 329640);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 7356.7117);
  EXPECT_EQ(sequence.frame(0).unfilteredTimestamp_s, 7356.699);
  EXPECT_EQ(Transform(sequence, 0, "ProbeToTracker").matrix(0, 0), 0.458224);
  EXPECT_EQ(sequence.frame(4999).frameNumber, 335257);
  EXPECT_EQ(sequence.frame(4999).timestamp_s, 7481.374443);
  EXPECT_EQ(Transform(sequence, 4999, "StylusToTracker").matrix(2, 0), 9.98398e-5);
  EXPECT_TRUE(std::signbit(Transform(sequence, 4999, "ReferenceToTracker").matrix(3, 0)))
      << "PLUS wrote -0";
  EXPECT_EQ(sequence.frame(4999).imageStatus, ImageStatus::kInvalid);
}

TEST(PlusDataSequenceTest, WaterTankTrackerBufferTrimmed) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "WaterTankBottomTranslationTrackerBuffer-trimmed.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), 801u);
  EXPECT_FALSE(sequence.geometry().HasPixels()) << "ElementType = MET_OTHER, DimSize = 0 0 801";
  EXPECT_EQ(sequence.frame(0).frameNumber, 332203);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 7415.679586);
  EXPECT_EQ(sequence.frame(0).unfilteredTimestamp_s, 7415.68);
  EXPECT_EQ(Transform(sequence, 0, "ProbeToTracker").matrix(0, 3), 194.556);
  EXPECT_EQ(sequence.frame(800).frameNumber, 333152);
  EXPECT_EQ(sequence.frame(800).timestamp_s, 7436.385229);
  EXPECT_EQ(Transform(sequence, 800, "StylusToTracker").matrix(2, 0), 8.6288e-5);
  EXPECT_EQ(HeaderValue(sequence, "UltrasoundImageType"), "XX");
}

TEST(PlusDataSequenceTest, WaterTankVideoBuffer) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "WaterTankBottomTranslationVideoBuffer.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), 201u);
  EXPECT_EQ(sequence.geometry().width, 820u);
  EXPECT_EQ(sequence.geometry().height, 616u);
  EXPECT_TRUE(sequence.TransformNames().empty());
  EXPECT_EQ(sequence.frame(0).frameNumber, 1449);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 7417.7313);
  EXPECT_EQ(sequence.frame(0).unfilteredTimestamp_s, 7417.73);
  EXPECT_EQ(sequence.frame(200).frameNumber, 1651);
  EXPECT_EQ(sequence.frame(200).timestamp_s, 7435.148643);
  EXPECT_EQ(HeaderValue(sequence, "UltrasoundImageType"), "BRIGHTNESS");
  EXPECT_EQ(PixelSum(sequence), 47136745u);
  EXPECT_EQ(PixelSum(sequence, 50), 315740u);
}

TEST(PlusDataSequenceTest, FCalCalibration3NWires) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "fCal_Test_Calibration_3NWires.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), 188u);
  EXPECT_EQ(sequence.geometry().width, 820u);
  EXPECT_EQ(sequence.frame(0).timestamp_s, 425.398686);
  EXPECT_EQ(Transform(sequence, 0, "ProbeToTracker").matrix(0, 3), 264.765);
  EXPECT_EQ(Transform(sequence, 0, "StylusToTracker").status, TransformStatus::kOk);
  EXPECT_EQ(sequence.frame(187).timestamp_s, 440.246214);
  EXPECT_EQ(Transform(sequence, 187, "StylusToTracker").matrix(0, 3), 79.251);
  EXPECT_FALSE(sequence.frame(0).frameNumber.has_value());
  EXPECT_EQ(PixelSum(sequence), 54461215u);
  EXPECT_EQ(PixelSum(sequence, 50), 282730u);
}

TEST(PlusDataSequenceTest, EveryFileReadsBackUnchangedAfterWriting) {
  TemporaryFolder folder;
  for (const std::string& name : PlusSequenceFiles()) {
    EMTRUST_REQUIRE_PLUS_DATA(path, name);
    const Sequence original = ReadSequence(path);
    for (const bool compress : {false, true}) {
      const std::string copy = folder.Path(name);
      WriteSequence(copy, original, {compress});
      EXPECT_TRUE(SameSequence(original, ReadSequence(copy))) << name << " compress " << compress;
    }
  }
}

TEST(PlusDataSequenceTest, ConvertsBetweenFormatsKeepingContent) {
  TemporaryFolder folder;
  for (const std::string& name : PlusSequenceFiles()) {
    EMTRUST_REQUIRE_PLUS_DATA(path, name);
    const Sequence original = ReadSequence(path);
    const bool isNrrd = name.size() > 5 && name.substr(name.size() - 5) == ".nrrd";
    const std::string converted = folder.Path(isNrrd ? "converted.igs.mha" : "converted.igs.nrrd");
    WriteSequence(converted, original, {true});
    Sequence back = ReadSequence(converted);
    if (isNrrd) {  // MetaIO adds the fields PLUS always writes there
      std::vector<SequenceField>& fields = back.headerFields();
      fields.erase(std::remove_if(fields.begin(), fields.end(),
                                  [](const SequenceField& field) {
                                    return field.name == "AnatomicalOrientation" ||
                                           field.name == "CenterOfRotation";
                                  }),
                   fields.end());
    }
    EXPECT_TRUE(SameSequence(original, back)) << name;
  }
}

// The header of a sequence file as (key, value) lines, comments and the magic included; keys
// and values trimmed.
std::vector<std::pair<std::string, std::string>> HeaderLines(const std::string& bytes) {
  const bool nrrd = bytes.rfind("NRRD", 0) == 0;
  std::vector<std::pair<std::string, std::string>> lines;
  std::size_t start = 0;
  while (start < bytes.size()) {
    const std::size_t end = bytes.find('\n', start);
    const std::string line = bytes.substr(start, end - start);
    start = end + 1;
    if (nrrd && line.empty()) break;
    const std::size_t separator = line.find(nrrd ? ':' : '=');
    const auto trim = [](std::string text) {
      text.erase(0, text.find_first_not_of(" \r="));
      text.erase(text.find_last_not_of(" \r") + 1);
      return text;
    };
    if (separator == std::string::npos || line[0] == '#') {
      lines.emplace_back(line, "");
    } else {
      lines.emplace_back(trim(line.substr(0, separator)), trim(line.substr(separator + 1)));
    }
    if (!nrrd && lines.back().first == "ElementDataFile") break;
  }
  return lines;
}

// Whether two values say the same: word by word, numbers compared as numbers ("345.706100" and
// "345.7061", "-8.43482e-005" and "-8.43482e-05"), padding ignored.
bool SameValue(const std::string& a, const std::string& b) {
  std::istringstream left(a);
  std::istringstream right(b);
  std::string x;
  std::string y;
  while (true) {
    const bool more = static_cast<bool>(left >> x);
    if (more != static_cast<bool>(right >> y)) return false;
    if (!more) return true;
    char* xEnd = nullptr;
    char* yEnd = nullptr;
    const double xValue = std::strtod(x.c_str(), &xEnd);
    const double yValue = std::strtod(y.c_str(), &yEnd);
    const bool numbers = *xEnd == '\0' && *yEnd == '\0';
    if (numbers ? xValue != yValue : x != y) return false;
  }
}

TEST(PlusDataSequenceTest, WrittenHeadersHavePlusLayout) {
  TemporaryFolder folder;
  for (const std::string& name : PlusSequenceFiles()) {
    // Its ReferenceToTracker transform has no status lines; PLUS writes one for every tracked
    // transform, and so does the writer (OK, as the reader takes it).
    if (name == "TransformInterpolationTest.igs.mha") continue;
    EMTRUST_REQUIRE_PLUS_DATA(path, name);
    const std::string original = ReadFileBytes(path);
    const bool compressed = original.find("CompressedData = True") != std::string::npos ||
                            original.find("encoding: gz") != std::string::npos;
    WriteSequence(folder.Path(name), ReadSequence(path), {compressed});
    const auto expected = HeaderLines(original);
    const auto written = HeaderLines(ReadFileBytes(folder.Path(name)));
    ASSERT_EQ(written.size(), expected.size()) << name;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(written[i].first, expected[i].first) << name << " line " << i + 1;
      const bool sizeOrType =
          expected[i].first == "CompressedDataSize" || expected[i].second == "MET_OTHER";
      EXPECT_TRUE(sizeOrType || SameValue(written[i].second, expected[i].second))
          << name << " line " << i + 1 << ": " << written[i].first << " = " << written[i].second
          << ", PLUS wrote " << expected[i].second;
    }
  }
}

TEST(PlusDataSequenceTest, TruncatedRealFilesFailNamingTheFile) {
  TemporaryFolder folder;
  for (const std::string& name :
       {std::string("NwirePhantomFreehand.igs.mha"), std::string("NwirePhantomFreehand.igs.nrrd"),
        std::string("TransformInterpolationTest.igs.mha")}) {
    EMTRUST_REQUIRE_PLUS_DATA(path, name);
    const std::string bytes = ReadFileBytes(path);
    for (const double fraction : {0.0, 0.01, 0.05, 0.1, 0.3, 0.5, 0.9, 0.999}) {
      const std::string cut = folder.Path("cut-" + name);
      WriteFileBytes(cut, bytes.substr(0, static_cast<std::size_t>(fraction * bytes.size())));
      EXPECT_TRUE(ReadFailsWith(cut, {"expected"})) << name << " cut at " << fraction;
    }
  }
  EMTRUST_REQUIRE_PLUS_DATA(tracker, "WaterTankBottomTranslationTrackerBuffer.igs.mha");
  const std::string bytes = ReadFileBytes(tracker);
  const std::string cut = folder.Path("cut-tracker.igs.mha");
  WriteFileBytes(cut, bytes.substr(0, bytes.size() / 2));
  EXPECT_TRUE(ReadFailsWith(cut, {"ElementDataFile"}));
}

}  // namespace
}  // namespace emtrust
