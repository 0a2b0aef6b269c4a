#pragma once

#include <functional>
#include <string>
#include <vector>

#include "IGTL/Remote/CommandDispatcher.h"
#include "IO/Sequence/SequenceAppender.h"

namespace emtrust {

// A VirtualCapture device: what StartRecording and StopRecording switch. The functions are called
// on the command service's thread and must be safe beside the threads that record.
struct CaptureControl {
  std::string deviceId = "CaptureDevice";
  // StartRecording without OutputFilename records to this, the date and time added before its
  // extension ("Recording_20240131_142501.igs.mha"), as a PLUS VirtualCapture names its files.
  std::string baseFilename = "Recording.igs.mha";
  std::function<bool()> recording;
  // Throws InputError for a file that cannot be recorded to.
  std::function<void(const std::string& path)> start;
  // Finishes the recording: the files written and the frames in each, the main file first.
  std::function<std::vector<RecordedFile>()> stop;
};

// StartRecording (CaptureDeviceId, OutputFilename, EnableCompression) and StopRecording
// (CaptureDeviceId) as PlusServer answers them (PlusLib's vtkPlusStartStopRecordingCommand; the
// words are ours): without CaptureDeviceId the first capture device. FAIL for an unknown device, a
// file that is not .igs.mha or .mha (a .mhd name, as PLUS device sets have, is recorded as .mha),
// a start while recording and a stop while not. StopRecording's
// reply says how many frames went to which file; relative file names are the working folder's.
void AddCaptureCommands(CommandDispatcher* dispatcher, std::vector<CaptureControl> captures);

// "Recording.igs.mha" -> "Recording_20240131_142501.igs.mha" at the local time `when_s` (seconds
// since the epoch).
std::string StampedFilename(const std::string& base, double when_s);

}  // namespace emtrust
