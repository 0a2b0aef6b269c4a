#include "Host/RecordingThread.h"

#include <chrono>

#include "Host/HeapPolicy.h"

namespace emtrust {

RecordingThread::RecordingThread(const std::string& path)
    : path_(path), recorder_(path), thread_([this] { Run(); }) {}

RecordingThread::~RecordingThread() { Finish(); }

std::vector<RecordedFile> RecordingThread::Finish() {
  std::lock_guard<std::mutex> lock(finishMutex_);
  if (files_) return *files_;
  stop_ = true;
  queue_.Interrupt();
  thread_.join();
  recorder_.Close();
  files_ = recorder_.Files();
  return *files_;
}

std::vector<std::string> RecordingThread::notes() const {
  std::lock_guard<std::mutex> lock(notesMutex_);
  return notes_;
}

void RecordingThread::Run() {
  using Clock = std::chrono::steady_clock;
  std::vector<Message> batch;
  std::size_t notesSize = 0;
  Clock::time_point nextFlush = Clock::now() + std::chrono::milliseconds(500);
  for (;;) {
    const bool stopping = stop_.load();
    batch.clear();
    queue_.PopAll(&batch, std::chrono::milliseconds(stopping ? 0 : 100));
    for (const Message& message : batch) recorder_.Record(message);
    recorded_ = recorder_.recorded();
    skipped_ = recorder_.skipped();
    if (recorder_.notes().size() != notesSize) {
      std::lock_guard<std::mutex> lock(notesMutex_);
      notes_ = recorder_.notes();
      notesSize = notes_.size();
    }
    if (Clock::now() >= nextFlush) {
      recorder_.FlushIfDue();
      // The heap keeps what frames once took (HeapPolicy.h): frames that piled up while this
      // thread was held up (the disk, the machine's load) would stay resident for good. With
      // the batch written, what is free goes back, at most a look-in later.
      batch.clear();
      ReturnFreeHeapPages();
      ++heapReturns_;
      nextFlush = Clock::now() + std::chrono::milliseconds(500);
    }
    if (stopping && batch.empty()) return;
  }
}

}  // namespace emtrust
