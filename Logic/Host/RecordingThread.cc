#include "Host/RecordingThread.h"

#include <chrono>

namespace emtrust {

RecordingThread::RecordingThread(const std::string& path)
    : path_(path), recorder_(path), thread_([this] { Run(); }) {}

RecordingThread::~RecordingThread() {
  stop_ = true;
  queue_.Interrupt();
  thread_.join();
  recorder_.Close();
}

void RecordingThread::Run() {
  using Clock = std::chrono::steady_clock;
  std::vector<Message> batch;
  Clock::time_point nextFlush = Clock::now() + std::chrono::milliseconds(500);
  for (;;) {
    const bool stopping = stop_.load();
    batch.clear();
    queue_.PopAll(&batch, std::chrono::milliseconds(stopping ? 0 : 100));
    for (const Message& message : batch) recorder_.Record(message);
    recorded_ = recorder_.recorded();
    if (Clock::now() >= nextFlush) {
      recorder_.Flush();
      nextFlush = Clock::now() + std::chrono::milliseconds(500);
    }
    if (stopping && batch.empty()) return;
  }
}

}  // namespace emtrust
