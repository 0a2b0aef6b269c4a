// SequenceStream: frame by frame, the frames and pixels of the whole-file reader, in memory of a
// frame; a file cut short or damaged gives the frames before it and an error naming the frame.
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceAppender.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceStream.h"
#include "IO/Sequence/SequenceWriter.h"
#include "SequenceTestSupport.h"

namespace emtrust {
namespace {

using testing::GreyGeometry;
using testing::MakeTestSequence;
using testing::ReadFileBytes;
using testing::WriteFileBytes;

constexpr std::size_t kFrames = 40;

struct Case {
  const char* name;
  bool compress;
};
const Case kCases[] = {
    {"rec.igs.mha", false}, {"rec.igs.mha", true}, {"rec.igs.nrrd", false}, {"rec.igs.nrrd", true}};

std::string Label(const Case& c) { return std::string(c.name) + (c.compress ? " gz" : " raw"); }

// Every frame's pixels equal the whole-file reader's, and what the header holds too.
::testing::AssertionResult SameAsWhole(SequenceStream& stream, const Sequence& whole,
                                       const std::vector<std::size_t>& order) {
  if (stream.geometry() != whole.geometry()) return ::testing::AssertionFailure() << "geometry";
  Sequence frames(whole.geometry(), whole.headerFields(), whole.frames(),
                  std::vector<std::uint8_t>(whole.pixels().size()));
  if (!testing::SameSequence(frames, Sequence(whole.geometry(), stream.headerFields(),
                                              stream.frames(), frames.pixels()))) {
    return ::testing::AssertionFailure() << "frame fields";
  }
  const std::size_t bytes = whole.geometry().FrameBytes();
  for (const std::size_t k : order) {
    if (std::memcmp(stream.FramePixels(k), whole.FramePixels(k), bytes) != 0) {
      return ::testing::AssertionFailure() << "pixels of frame " << k;
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<std::size_t> InOrder(std::size_t count) {
  std::vector<std::size_t> order(count);
  for (std::size_t k = 0; k < count; ++k) order[k] = k;
  return order;
}

TEST(SequenceStream, GivesTheFramesAndPixelsOfTheWholeFileReaderInEveryEncoding) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(31, 17), kFrames, 7);
  for (const Case& c : kCases) {
    const std::string path = folder.Path(c.name);
    WriteSequence(path, sequence, {c.compress});
    const Sequence whole = ReadSequence(path);
    SequenceStream stream(path);
    EXPECT_EQ(stream.frameCount(), kFrames) << Label(c);
    EXPECT_TRUE(SameAsWhole(stream, whole, InOrder(kFrames))) << Label(c);
    // Forward with gaps, then back to the start and to frames already passed.
    SequenceStream jumping(path);
    EXPECT_TRUE(SameAsWhole(jumping, whole, {3, 4, 17, 39, 0, 38, 12, 12, 5})) << Label(c);
    SequenceStream inMemory = SequenceStream::FromBytes(ReadFileBytes(path), "memory");
    EXPECT_TRUE(SameAsWhole(inMemory, whole, {0, 20, 10, 39})) << Label(c);
  }
}

TEST(SequenceStream, ReadsALiveRecordingsSeparateDataFile) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(16, 12), 9, 3);
  SequenceAppender appender(folder.Path("live.igs.mha"), sequence.geometry(),
                            sequence.headerFields(), {0.0, false});
  for (std::size_t k = 0; k < sequence.frameCount(); ++k) {
    appender.Append(sequence.frame(k), sequence.FramePixels(k));
  }
  appender.Flush();
  SequenceStream stream(folder.Path("live.igs.mha"));
  EXPECT_TRUE(SameAsWhole(stream, ReadSequence(folder.Path("live.igs.mha")),
                          InOrder(sequence.frameCount())));
}

TEST(SequenceStream, TrackerOnlyRecordingsHaveFramesAndNoPixels) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(ImageGeometry{}, 5, 1);
  WriteSequence(folder.Path("t.igs.mha"), sequence);
  SequenceStream stream(folder.Path("t.igs.mha"));
  EXPECT_EQ(stream.frameCount(), 5u);
  EXPECT_FALSE(stream.geometry().HasPixels());
  EXPECT_THROW(stream.FramePixels(0), std::out_of_range);
  const Sequence frames = std::move(stream).TakeWithoutPixels();
  EXPECT_TRUE(testing::SameSequence(sequence, frames));
}

// A tracking recording's frames are kept for the whole command (hours of them, evaluate and
// detect): each frame's transforms take the room they need, not the room a list grown one by one
// leaves (10 transforms a frame held 16).
TEST(SequenceStream, KeepsEachFramesTransformsInListsOfTheirSize) {
  const testing::TemporaryFolder folder;
  Sequence sequence = MakeTestSequence(ImageGeometry{}, 4, 2);
  for (std::size_t k = 0; k < sequence.frameCount(); ++k) {
    SequenceFrame& frame = sequence.frame(k);
    for (int t = 0; t < 9; ++t) {
      frame.transforms.push_back({"Extra" + std::to_string(t) + "ToTracker",
                                  Eigen::Matrix4d::Identity(), TransformStatus::kOk});
    }
  }
  WriteSequence(folder.Path("t.igs.mha"), sequence);
  const Sequence frames = SequenceStream(folder.Path("t.igs.mha")).TakeWithoutPixels();
  ASSERT_EQ(frames.frameCount(), sequence.frameCount());
  for (std::size_t k = 0; k < frames.frameCount(); ++k) {
    ASSERT_EQ(frames.frame(k).transforms.size(), sequence.frame(k).transforms.size()) << k;
    EXPECT_EQ(frames.frame(k).transforms.capacity(), frames.frame(k).transforms.size()) << k;
  }
}

// The message names the file and the frame; the frames before the cut read as they were.
void ExpectCutAt(SequenceStream& stream, const Sequence& whole, const std::string& path,
                 const std::string& label) {
  std::size_t good = 0;
  std::string message;
  const std::size_t bytes = whole.geometry().FrameBytes();
  for (std::size_t k = 0; k < stream.frameCount(); ++k) {
    try {
      const std::uint8_t* pixels = stream.FramePixels(k);
      ASSERT_EQ(std::memcmp(pixels, whole.FramePixels(k), bytes), 0) << label << " frame " << k;
      ++good;
    } catch (const InputError& error) {
      message = error.what();
      break;
    }
  }
  ASSERT_FALSE(message.empty()) << label << ": read to the end";
  EXPECT_GT(good, 0u) << label;
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("frame " + std::to_string(good)), std::string::npos)
      << label << ": " << message;
}

TEST(SequenceStream, AFileCutShortGivesTheFramesBeforeAndNamesTheFrame) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(64, 48), kFrames, 11);
  for (const Case& c : kCases) {
    const std::string path = folder.Path(c.name);
    WriteSequence(path, sequence, {c.compress});
    const std::string bytes = ReadFileBytes(path);
    const std::size_t data = sequence.geometry().FrameBytes() * kFrames;
    // Cut in the middle of the pixel data (raw: in frame 25; compressed: about as far in).
    const std::size_t keep = bytes.size() - (c.compress ? (bytes.size() - 4000) / 3 : data * 3 / 8);
    WriteFileBytes(path, std::string_view(bytes).substr(0, keep));
    EXPECT_THROW(ReadSequence(path), InputError) << Label(c);
    SequenceStream stream(path);
    ExpectCutAt(stream, sequence, path, Label(c));
  }
}

TEST(SequenceStream, CorruptCompressedDataGivesTheFramesBeforeAndNamesTheFrame) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(64, 48), kFrames, 12);
  for (const Case& c : {kCases[1], kCases[3]}) {
    const std::string path = folder.Path(c.name);
    WriteSequence(path, sequence, {true});
    std::string bytes = ReadFileBytes(path);
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) bytes[i] ^= 0x5a;
    WriteFileBytes(path, bytes);
    // zlib may inflate damaged data into wrong bytes for a while before it can tell (at the
    // latest by the checksum at the end): the frames before the damage are right, and the error
    // names the frame it is found in.
    SequenceStream stream(path);
    std::size_t right = 0;
    bool wrong = false;
    std::string message;
    std::size_t at = 0;
    for (; at < stream.frameCount(); ++at) {
      try {
        const bool same = std::memcmp(stream.FramePixels(at), sequence.FramePixels(at),
                                      sequence.geometry().FrameBytes()) == 0;
        wrong = wrong || !same;
        if (!wrong) ++right;
      } catch (const InputError& error) {
        message = error.what();
        break;
      }
    }
    ASSERT_FALSE(message.empty()) << Label(c) << ": damage not found";
    EXPECT_GT(right, 0u) << Label(c);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("frame " + std::to_string(at)), std::string::npos) << message;
  }
}

TEST(SequenceStream, RefusesAtOnceWhatNoFrameCouldBeRightWith) {
  const testing::TemporaryFolder folder;
  const Sequence sequence = MakeTestSequence(GreyGeometry(8, 8), 3, 2);
  WriteSequence(folder.Path("more.igs.mha"), sequence);
  WriteFileBytes(folder.Path("more.igs.mha"), ReadFileBytes(folder.Path("more.igs.mha")) + "xx");
  EXPECT_THROW(SequenceStream(folder.Path("more.igs.mha")), InputError) << "data beyond the sizes";
  const std::string bytes = FormatSequence(sequence, SequenceFormat::kMetaImage);
  WriteFileBytes(folder.Path("header.igs.mha"), bytes.substr(0, bytes.find("ElementDataFile")));
  EXPECT_THROW(SequenceStream(folder.Path("header.igs.mha")), InputError) << "header cut short";
  EXPECT_THROW(SequenceStream(folder.Path("none.igs.mha")), InputError);
}

// Heap in use (glibc), small blocks and mapped ones.
std::size_t HeapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

TEST(SequenceStream, HoldsOneFrameHoweverLongTheFile) {
  const testing::TemporaryFolder folder;
  ImageGeometry rgb = GreyGeometry(320, 240);
  rgb.components = 3;
  constexpr std::size_t kLong = 150;  // 35 MB of pixels
  for (const bool compress : {false, true}) {
    const std::string path = folder.Path("long.igs.mha");
    {
      SequenceAppender appender(path, rgb);
      const Sequence frames = MakeTestSequence(rgb, 1, 5);
      for (std::size_t k = 0; k < kLong; ++k) {
        SequenceFrame frame = frames.frame(0);
        frame.timestamp_s = double(k);
        appender.Append(frame, frames.FramePixels(0));
      }
    }
    if (compress) WriteSequence(path, ReadSequence(path), {true});
    const std::size_t before = HeapInUse();
    std::size_t peak = before;
    {
      SequenceStream stream(path);
      for (std::size_t k = 0; k < stream.frameCount(); ++k) {
        stream.FramePixels(k);
        peak = std::max(peak, HeapInUse());
      }
    }
    const std::size_t frameBytes = rgb.FrameBytes();
    EXPECT_LT(peak - before, 4 * frameBytes) << (compress ? "compressed" : "raw");
    std::size_t whole = 0;
    {
      const Sequence all = ReadSequence(path);
      whole = HeapInUse() - before;
    }
    EXPECT_GT(whole, kLong * frameBytes) << "the measure sees what the whole-file reader holds";
  }
}

}  // namespace
}  // namespace emtrust
