#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

#include "IO/Sequence/SequenceAppender.h"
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

constexpr double kNever_s = 1e9;

// The first `count` frames of `sequence`.
Sequence Prefix(const Sequence& sequence, std::size_t count) {
  const std::size_t bytes = count * sequence.geometry().FrameBytes();
  return Sequence(sequence.geometry(), sequence.headerFields(),
                  {sequence.frames().begin(), sequence.frames().begin() + count},
                  {sequence.pixels().begin(), sequence.pixels().begin() + bytes});
}

void AppendFrames(SequenceAppender* appender, const Sequence& sequence, std::size_t from,
                  std::size_t to) {
  for (std::size_t i = from; i < to; ++i) {
    appender->Append(sequence.frame(i),
                     sequence.geometry().HasPixels() ? sequence.FramePixels(i) : nullptr);
  }
}

// Runs `record` in a child process, which must end it by calling KillSelf() while its
// appender is alive: SIGKILL runs no destructors and flushes no stdio buffers, as when a
// recorder crashes or loses power.
void RunAndKill(const std::function<void()>& record) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      record();
    } catch (...) {
    }
    _exit(2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the recorder failed";
}

void KillSelf() { raise(SIGKILL); }

class SequenceAppenderTest : public ::testing::Test {
 protected:
  SequenceAppenderTest() : expected_(MakeTestSequence(GreyGeometry(6, 4), 7, 21)) {}
  std::string Path() const { return folder_.Path("rec.igs.mha"); }
  SequenceAppenderOptions Manual() const {
    SequenceAppenderOptions options;
    options.headerInterval_s = kNever_s;
    return options;
  }

  TemporaryFolder folder_;
  Sequence expected_;
};

TEST_F(SequenceAppenderTest, ClosedRecordingIsWhatWriteSequenceWrites) {
  SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields());
  EXPECT_EQ(appender.dataPath(), folder_.Path("rec.igs.raw"));
  AppendFrames(&appender, expected_, 0, expected_.frameCount());
  EXPECT_EQ(appender.frameCount(), expected_.frameCount());
  appender.Close();
  EXPECT_EQ(ReadFileBytes(Path()), FormatSequence(expected_, SequenceFormat::kMetaImage));
  EXPECT_FALSE(std::filesystem::exists(appender.dataPath()));
  EXPECT_THROW(appender.Append(expected_.frame(0)), std::logic_error);
}

TEST_F(SequenceAppenderTest, RecordingIsReadableWhileItGrows) {
  SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), Manual());
  EXPECT_EQ(ReadSequence(Path()).frameCount(), 0u);
  AppendFrames(&appender, expected_, 0, 3);
  appender.Flush();
  EXPECT_TRUE(SameSequence(Prefix(expected_, 3), ReadSequence(Path())));
  AppendFrames(&appender, expected_, 3, 5);
  EXPECT_TRUE(SameSequence(Prefix(expected_, 3), ReadSequence(Path())))
      << "unflushed frames stay out of the header";
  appender.Flush();
  EXPECT_TRUE(SameSequence(Prefix(expected_, 5), ReadSequence(Path())));
  EXPECT_NE(ReadFileBytes(Path()).find("ElementDataFile = rec.igs.raw\n"), std::string::npos);
}

TEST_F(SequenceAppenderTest, KilledRecorderLosesOnlyFramesAfterTheLastFlush) {
  RunAndKill([&] {
    SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), Manual());
    AppendFrames(&appender, expected_, 0, 4);
    appender.Flush();
    AppendFrames(&appender, expected_, 4, 7);
    KillSelf();
  });
  EXPECT_TRUE(SameSequence(Prefix(expected_, 4), ReadSequence(Path())));
}

TEST_F(SequenceAppenderTest, KilledRecorderWithZeroIntervalLosesNothing) {
  RunAndKill([&] {
    SequenceAppenderOptions options;
    options.headerInterval_s = 0.0;
    SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), options);
    AppendFrames(&appender, expected_, 0, 7);
    KillSelf();
  });
  EXPECT_TRUE(SameSequence(expected_, ReadSequence(Path())));
}

TEST_F(SequenceAppenderTest, TornFrameAtTheEndOfTheDataFileIsIgnored) {
  SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), Manual());
  AppendFrames(&appender, expected_, 0, 3);
  appender.Flush();
  std::FILE* data = std::fopen(appender.dataPath().c_str(), "ab");
  ASSERT_NE(data, nullptr);
  std::fputs("half a frame", data);
  std::fclose(data);
  EXPECT_TRUE(SameSequence(Prefix(expected_, 3), ReadSequence(Path())));
}

TEST_F(SequenceAppenderTest, WithoutMergeTheHeaderKeepsNamingTheDataFile) {
  SequenceAppenderOptions options;
  options.mergeOnClose = false;
  SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), options);
  AppendFrames(&appender, expected_, 0, expected_.frameCount());
  appender.Close();
  EXPECT_TRUE(std::filesystem::exists(appender.dataPath()));
  EXPECT_NE(ReadFileBytes(Path()).find("ElementDataFile = rec.igs.raw\n"), std::string::npos);
  EXPECT_TRUE(SameSequence(expected_, ReadSequence(Path())));
}

TEST_F(SequenceAppenderTest, DestructorFinishesTheRecording) {
  {
    SequenceAppender appender(Path(), expected_.geometry(), expected_.headerFields(), Manual());
    AppendFrames(&appender, expected_, 0, expected_.frameCount());
  }
  EXPECT_TRUE(SameSequence(expected_, ReadSequence(Path())));
  EXPECT_FALSE(std::filesystem::exists(folder_.Path("rec.igs.raw")));
}

// Hours of tracking hold hundreds of megabytes of frame fields: they wait in a file, not in
// memory, and each header rewrite copies them from there.
TEST_F(SequenceAppenderTest, MemoryStaysTheSameHoweverManyFrames) {
  const Sequence frames = MakeTestSequence(ImageGeometry(), 1, 23);
  SequenceAppenderOptions options;
  options.headerInterval_s = 0.05;
  SequenceAppender appender(Path(), frames.geometry(), frames.headerFields(), options);
  auto heapInUse = [] {
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
  };
  SequenceFrame frame = frames.frame(0);
  std::size_t warm = 0;
  constexpr std::size_t kFrames = 40000;  // about 25 MB of frame fields
  for (std::size_t k = 0; k < kFrames; ++k) {
    frame.timestamp_s = 0.01 * double(k);
    appender.Append(frame);
    if (k == 2000) warm = heapInUse();
  }
  EXPECT_LT(heapInUse(), warm + (1u << 20)) << "frame fields held in memory";
  EXPECT_TRUE(std::filesystem::exists(folder_.Path("rec.igs.fields")));
  appender.Close();
  EXPECT_FALSE(std::filesystem::exists(folder_.Path("rec.igs.fields")));
  const Sequence read = ReadSequence(Path());
  ASSERT_EQ(read.frameCount(), kFrames);
  EXPECT_EQ(read.frame(kFrames - 1).timestamp_s, frame.timestamp_s);
}

TEST_F(SequenceAppenderTest, TrackerOnlyRecordingNeedsNoDataFile) {
  const Sequence trackerOnly = MakeTestSequence(ImageGeometry(), 5, 22);
  SequenceAppender appender(Path(), trackerOnly.geometry(), trackerOnly.headerFields(), Manual());
  EXPECT_TRUE(appender.dataPath().empty());
  AppendFrames(&appender, trackerOnly, 0, 5);
  appender.Flush();
  const std::string bytes = ReadFileBytes(Path());
  EXPECT_EQ(bytes.substr(bytes.size() - 24), "ElementDataFile = LOCAL\n");
  EXPECT_TRUE(SameSequence(trackerOnly, ReadSequence(Path())));
}

TEST_F(SequenceAppenderTest, RefusesNrrdAndUnwritableInput) {
  EXPECT_THROW(SequenceAppender(folder_.Path("rec.igs.nrrd"), expected_.geometry()),
               std::invalid_argument);
  EXPECT_THROW(SequenceAppender(Path(), expected_.geometry(), {{"DimSize", "1 2 3"}}),
               std::invalid_argument);
  SequenceAppender appender(Path(), expected_.geometry());
  SequenceFrame frame = expected_.frame(0);
  frame.transforms[0].matrix(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(appender.Append(frame), std::invalid_argument);
  EXPECT_EQ(appender.frameCount(), 0u);
}

}  // namespace
}  // namespace emtrust
