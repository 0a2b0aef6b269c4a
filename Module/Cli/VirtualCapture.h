#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "IGTL/Devices/DeviceList.h"
#include "IGTL/Messages.h"
#include "IGTL/Remote/CaptureCommands.h"
#include "IO/Sequence/SequenceAppender.h"

namespace emtrust {
class RecordingThread;
}

namespace emtrust::cli {

// A VirtualCapture device of `emtrust devices`: while recording, every message the server
// broadcasts goes to a PLUS sequence file (MessageRecorder: tracking in the file named, each
// image stream beside it), written on a thread of its own (RecordingThread, as `emtrust run
// --record`) so that the stream is never held up by the disk. StartRecording and StopRecording
// switch it (Control()).
class VirtualCapture {
 public:
  VirtualCapture(std::string deviceId, VirtualCaptureSettings settings);
  ~VirtualCapture();  // finishes a recording under way
  VirtualCapture(const VirtualCapture&) = delete;
  VirtualCapture& operator=(const VirtualCapture&) = delete;

  // Any thread: hands `message` to the recording, if one is under way.
  void Record(const Message& message);
  bool recording() const;
  // Throws InputError when `path` cannot be recorded to (not .mha, a folder that is not there).
  void Start(const std::string& path);
  // The files written and their frames, the tracking file first; none when not recording.
  // Messages lost on the way (a full queue, a message no file holds) are counted on stderr.
  std::vector<RecordedFile> Stop();

  const std::string& deviceId() const { return deviceId_; }
  const VirtualCaptureSettings& settings() const { return settings_; }
  // For AddCaptureCommands; the capture must outlive the dispatcher's use of it.
  CaptureControl Control();

 private:
  const std::string deviceId_;
  const VirtualCaptureSettings settings_;
  mutable std::mutex mutex_;
  std::unique_ptr<RecordingThread> active_;
};

}  // namespace emtrust::cli
