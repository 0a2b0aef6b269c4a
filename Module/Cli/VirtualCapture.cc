#include "VirtualCapture.h"

#include <cstdio>
#include <stdexcept>

#include "Core/Geometry/InputError.h"
#include "Host/RecordingThread.h"

namespace emtrust::cli {

VirtualCapture::VirtualCapture(std::string deviceId, VirtualCaptureSettings settings)
    : deviceId_(std::move(deviceId)), settings_(std::move(settings)) {}

VirtualCapture::~VirtualCapture() { Stop(); }

void VirtualCapture::Record(const Message& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (active_) active_->Record(message);
}

bool VirtualCapture::recording() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return active_ != nullptr;
}

void VirtualCapture::Start(const std::string& path) {
  // Before the recorder opens the file: a second start must not truncate the first's.
  if (recording()) throw InputError(deviceId_ + ": recording to file is already in progress");
  std::unique_ptr<RecordingThread> started;
  try {
    started = std::make_unique<RecordingThread>(path);
  } catch (const std::exception& error) {
    throw InputError(deviceId_, "OutputFilename", "a sequence file that can be written",
                     path + " (" + error.what() + ")");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  active_ = std::move(started);
}

std::vector<RecordedFile> VirtualCapture::Stop() {
  std::unique_ptr<RecordingThread> finished;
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
