#pragma once

#include <functional>
#include <string>
#include <vector>

#include "IGTL/Remote/CommandDispatcher.h"
#include "IO/Sequence/SequenceAppender.h"

namespace emtrust {

// What a host's downstream server (`emtrust run --listen`, `EMTrustHost --listen`) answers of
// PLUS's remote control, so that Slicer's Plus Remote and PlusServerRemoteControl can drive it
// as they drive a PlusServer. It presents itself as a device set of two devices:
//   EMTrustDevice (type EMTrust), output channel EMTrustStream: the results it serves;
//   CaptureDevice (type VirtualCapture): StartRecording / StopRecording record every received
//   message as `--record` does (OnlineSession::StartRecording).
// RequestChannelIds, RequestDeviceIds (also by DeviceType), StartRecording, StopRecording;
// every other command gets PLUS's FAIL reply.
inline constexpr const char* kSessionDeviceId = "EMTrustDevice";
inline constexpr const char* kSessionDeviceType = "EMTrust";
inline constexpr const char* kSessionChannelId = "EMTrustStream";
inline constexpr const char* kSessionCaptureId = "CaptureDevice";

struct SessionRecordingControl {
  std::function<bool()> recording;
  std::function<void(const std::string& path)> start;  // throws InputError for a bad path
  std::function<std::vector<RecordedFile>()> stop;
};

// Without OutputFilename a recording goes to EMTrustRecording_<date>_<time>.igs.mha in the
// working folder, as a PLUS VirtualCapture stamps its BaseFilename.
CommandDispatcher SessionCommands(SessionRecordingControl recording);

}  // namespace emtrust
