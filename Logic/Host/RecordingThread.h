#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "Host/MessageQueue.h"
#include "Pipeline/MessageRecorder.h"

namespace emtrust {

// `emtrust run --record` on a thread of its own, so that writing a frame to disk never delays
// the pipeline: the pipeline's threads hand their messages over once done with them, and the
// files are flushed twice a second (a killed process loses at most the last second), when the
// free heap also goes back to the system.
class RecordingThread {
 public:
  // Throws std::invalid_argument unless `path` ends in .igs.mha or .mha.
  explicit RecordingThread(const std::string& path);
  ~RecordingThread();  // Finish()

  // Records what was handed over, closes the files and returns them with their frames, the
  // tracking file first; what is handed over afterwards is not recorded. Any thread, once or more.
  std::vector<RecordedFile> Finish();

  // Any thread. Returns false when the queue was full and the oldest message was dropped.
  bool Record(Message message) { return queue_.Push(std::move(message)); }

  const std::string& path() const { return path_; }
  std::uint64_t recorded() const { return recorded_.load(); }
  std::uint64_t dropped() const { return queue_.dropped(); }
  // Messages no file could hold (MessageRecorder::skipped), and the new files opened for a
  // change of an image stream's geometry (MessageRecorder::notes).
  std::uint64_t skipped() const { return skipped_.load(); }
  std::vector<std::string> notes() const;
  // How often the free heap went back to the system (twice a second, after a batch).
  std::uint64_t heapReturns() const { return heapReturns_.load(); }

 private:
  void Run();

  std::string path_;
  MessageRecorder recorder_;
  MessageQueue queue_{4096};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> recorded_{0};
  std::atomic<std::uint64_t> skipped_{0};
  std::atomic<std::uint64_t> heapReturns_{0};
  mutable std::mutex notesMutex_;
  std::vector<std::string> notes_;  // a copy of the recorder's, for other threads
  std::mutex finishMutex_;
  std::optional<std::vector<RecordedFile>> files_;  // once finished
  std::thread thread_;
};

}  // namespace emtrust
