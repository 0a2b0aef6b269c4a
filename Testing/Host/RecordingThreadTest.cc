// RecordingThread (run --record) with the heap kept as emtrust's main keeps it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "Host/HeapPolicy.h"
#include "Host/RecordingThread.h"

namespace emtrust {
namespace {

// The process's own allocations resident (RssAnon of /proc/self/status), kB.
long AnonymousResident_kB() {
  std::ifstream status("/proc/self/status");
  std::string word;
  long kB = 0;
  while (status >> word) {
    if (word == "RssAnon:" && status >> kB) return kB;
  }
  return -1;
}

ImageMessage Frame(int index) {
  ImageMessage image;
  image.deviceName = "Video";
  image.timestamp_s = 0.04 * index;
  image.width = 1024;
  image.height = 1024;
  image.pixels.assign(1024 * 1024, std::uint8_t(index));
  return image;
}

// A backlog of frames (here 64 MB handed over at once, as when the recording thread was held up
// by the disk or the machine's load) is resident only while it waits: once written, its pages go
// back while it runs, although the heap keeps large blocks (M_TRIM_THRESHOLD of 256 MB). Before,
// each backlog
// raised `run --record`'s memory for good: 1.37x its own allocations over a 20-minute soak.
TEST(RecordingThreadTest, ABacklogOfFramesIsNotResidentOnceWritten) {
  KeepLargeBlocksInTheHeap();
  const auto folder = std::filesystem::temp_directory_path() /
                      ("emtrust_recording_thread_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "rec.igs.mha").string();
  constexpr int kFrames = 64;
  {
    RecordingThread recording(path);
    const long before_kB = AnonymousResident_kB();
    std::vector<Message> backlog;
    for (int k = 0; k < kFrames; ++k) backlog.emplace_back(Frame(k));
    ASSERT_GT(AnonymousResident_kB() - before_kB, 60 * 1024);  // the backlog is there
    for (Message& frame : backlog) ASSERT_TRUE(recording.Record(std::move(frame)));
    backlog = {};
    // Recorded, then a look-in of the running thread after it (bounded waits).
    for (int wait = 0; wait < 3000 && recording.recorded() < kFrames; ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(recording.recorded(), std::uint64_t(kFrames));
    const std::uint64_t returns = recording.heapReturns();
    for (int wait = 0; wait < 300 && recording.heapReturns() <= returns; ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(recording.heapReturns(), returns);
    EXPECT_LT(AnonymousResident_kB() - before_kB, 16 * 1024);
    const std::vector<RecordedFile> files = recording.Finish();
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[1].frames, std::size_t(kFrames));
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace emtrust
