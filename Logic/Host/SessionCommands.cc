#include "Host/SessionCommands.h"

#include "IGTL/Remote/CaptureCommands.h"
#include "IGTL/Remote/IdCommands.h"

namespace emtrust {

CommandDispatcher SessionCommands(SessionRecordingControl recording) {
  CommandDispatcher dispatcher;
  AddIdCommands(&dispatcher, {{kSessionDeviceId, kSessionDeviceType, {kSessionChannelId}},
                              {kSessionCaptureId, "VirtualCapture", {}}});
  CaptureControl capture;
  capture.deviceId = kSessionCaptureId;
  capture.baseFilename = "EMTrustRecording.igs.mha";
  capture.recording = std::move(recording.recording);
  capture.start = std::move(recording.start);
  capture.stop = std::move(recording.stop);
  AddCaptureCommands(&dispatcher, {std::move(capture)});
  return dispatcher;
}

}  // namespace emtrust
