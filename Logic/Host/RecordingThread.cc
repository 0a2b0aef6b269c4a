#include "Host/RecordingThread.h"

#include <algorithm>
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

// The heap keeps what a backlog of frames took (HeapPolicy.h); once written, it goes back.
void RecordingThread::ReturnBacklogPages(std::vector<Message>* batch) {
  const auto images = std::count_if(batch->begin(), batch->end(), [](const Message& m) {
    return std::holds_alternative<ImageMessage>(m);
  });
  if (std::size_t(images) < kBacklogImages) return;
  batch->clear();
  batch->shrink_to_fit();  // its slots were the backlog's too
  ReturnFreeHeapPages();
  ++backlogsReturned_;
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
      nextFlush = Clock::now() + std::chrono::milliseconds(500);
    }
    const bool drained = batch.empty();
    ReturnBacklogPages(&batch);
    if (stopping && drained) return;
  }
}

}  // namespace emtrust
