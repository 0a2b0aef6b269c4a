#include "VirtualCapture.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/MessageQueue.h"
#include "Pipeline/MessageRecorder.h"

namespace emtrust::cli {

// One recording: a queue the streamer fills and a thread that empties it into the files.
class VirtualCapture::Recording {
 public:
  explicit Recording(const std::string& path) : recorder_(path), thread_([this] { Run(); }) {}
  ~Recording() { Finish(); }

  void Push(const Message& message) { queue_.Push(message); }

  std::vector<RecordedFile> Finish() {
    if (thread_.joinable()) {
      stop_ = true;
      queue_.Interrupt();
      thread_.join();
      recorder_.Close();
    }
    return recorder_.Files();
  }
  // Messages lost: dropped while the disk fell behind, or that no file could hold.
  std::uint64_t dropped() const { return queue_.dropped(); }
  std::uint64_t skipped() const { return recorder_.skipped(); }

 private:
  void Run() {
    using Clock = std::chrono::steady_clock;
    std::vector<Message> batch;
    // Flushed twice a second: a killed server loses at most the last half second.
    Clock::time_point nextFlush = Clock::now() + std::chrono::milliseconds(500);
    for (;;) {
      const bool stopping = stop_.load();
      batch.clear();
      queue_.PopAll(&batch, std::chrono::milliseconds(stopping ? 0 : 100));
      for (const Message& message : batch) recorder_.Record(message);
      if (Clock::now() >= nextFlush) {
        recorder_.Flush();
        nextFlush = Clock::now() + std::chrono::milliseconds(500);
      }
      if (stopping && batch.empty()) return;
    }
  }

  MessageRecorder recorder_;
  // About two seconds of N-wire video; beyond, the oldest are dropped rather than memory grown.
  MessageQueue queue_{1024};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

VirtualCapture::VirtualCapture(std::string deviceId, VirtualCaptureSettings settings)
    : deviceId_(std::move(deviceId)), settings_(std::move(settings)) {}

VirtualCapture::~VirtualCapture() { Stop(); }

void VirtualCapture::Record(const Message& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (active_) active_->Push(message);
}

bool VirtualCapture::recording() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return active_ != nullptr;
}

void VirtualCapture::Start(const std::string& path) {
  // Before the recorder opens the file: a second start must not truncate the first's.
  if (recording()) throw InputError(deviceId_ + ": recording to file is already in progress");
  std::unique_ptr<Recording> started;
  try {
    started = std::make_unique<Recording>(path);
  } catch (const std::exception& error) {
    throw InputError(deviceId_, "OutputFilename", "a sequence file that can be written",
                     path + " (" + error.what() + ")");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  active_ = std::move(started);
}

std::vector<RecordedFile> VirtualCapture::Stop() {
  std::unique_ptr<Recording> finished;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished = std::move(active_);
  }
  if (!finished) return {};
  std::vector<RecordedFile> files = finished->Finish();
  if (finished->dropped() + finished->skipped() > 0) {
    std::fprintf(stderr,
                 "emtrust devices: %s: %llu messages not recorded (%llu dropped while the disk "
                 "fell behind, %llu no sequence file can hold)\n",
                 deviceId_.c_str(),
                 static_cast<unsigned long long>(finished->dropped() + finished->skipped()),
                 static_cast<unsigned long long>(finished->dropped()),
                 static_cast<unsigned long long>(finished->skipped()));
  }
  return files;
}

CaptureControl VirtualCapture::Control() {
  CaptureControl control;
  control.deviceId = deviceId_;
  control.baseFilename = settings_.baseFilename;
  control.recording = [this] { return recording(); };
  control.start = [this](const std::string& path) { Start(path); };
  control.stop = [this] { return Stop(); };
  return control;
}

}  // namespace emtrust::cli
