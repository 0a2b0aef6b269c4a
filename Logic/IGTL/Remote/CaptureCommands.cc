#include "IGTL/Remote/CaptureCommands.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>

namespace emtrust {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         EqualsIgnoringCase(std::string_view(text).substr(text.size() - suffix.size()), suffix);
}

bool IsTrue(const std::string* value) {
  return value && (EqualsIgnoringCase(*value, "true") || *value == "1");
}

double Now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

using Captures = std::shared_ptr<const std::vector<CaptureControl>>;

// The capture a command names, or the first; nullptr, with the failure's words in `error`.
const CaptureControl* Find(const Captures& captures, const RemoteCommand& command,
                           std::string* error) {
  const std::string* id = command.Attribute("CaptureDeviceId");
  for (const CaptureControl& capture : *captures) {
    if (!id || id->empty() || capture.deviceId == *id) return &capture;
  }
  *error = "VirtualCapture has not been found (" +
           (id && !id->empty() ? *id : std::string("no capture device in this device set")) +
           "), " + command.name;
  return nullptr;
}

std::string Prefix(const CaptureControl& capture, const std::string& command) {
  return "VirtualCapture (" + capture.deviceId + ") " + command + ": ";
}

CommandReply Start(const CaptureControl& capture, const RemoteCommand& command) {
  const std::string prefix = Prefix(capture, command.name);
  if (capture.recording()) {
    return CommandReply::Failure(prefix + "recording to file is already in progress");
  }
  const std::string* given = command.Attribute("OutputFilename");
  std::string path =
      given && !given->empty() ? *given : StampedFilename(capture.baseFilename, Now_s());
  std::string note;
  if (EndsWith(path, ".mhd")) {
    // PLUS device sets name detached MetaIO (.mhd + .raw); the same header with the pixels inside
    // reads in PLUS and Slicer alike.
    path.replace(path.size() - 4, 4, ".mha");
    note = " (as .mha, the pixels in the file: detached .mhd/.raw is not written)";
  }
  if (!EndsWith(path, ".mha")) {
    return CommandReply::Failure(prefix + "OutputFilename '" + path +
                                 "': expected a .igs.mha or .mha file (recorded live as MetaIO; "
                                 "convert to NRRD afterwards)");
  }
  capture.start(path);
  std::string message = prefix + "recording to " + path + note;
  if (IsTrue(command.Attribute("EnableCompression"))) {
    message += " (uncompressed: EnableCompression applies to NRRD recordings only)";
  }
  return CommandReply::Success(message, {{"OutputFilename", path}});
}

CommandReply Stop(const CaptureControl& capture, const RemoteCommand& command) {
  const std::string prefix = Prefix(capture, command.name);
  if (!capture.recording()) {
    return CommandReply::Failure(prefix + "recording to file is already stopped");
  }
  const std::vector<RecordedFile> files = capture.stop();
  std::string message = prefix + "recorded";
  Metadata parameters;
  for (std::size_t i = 0; i < files.size(); ++i) {
    message += std::string(i == 0 ? " " : "; ") + std::to_string(files[i].frames) + " frames to " +
               files[i].path;
    const std::string index = i == 0 ? "" : std::to_string(i);
    parameters.emplace_back("OutputFilename" + index, files[i].path);
    parameters.emplace_back("NumberOfFrames" + index, std::to_string(files[i].frames));
  }
  bool renamed = false;
  if (const std::string* rename = command.Attribute("OutputFilename");
      rename && !rename->empty() && (files.empty() || *rename != files.front().path)) {
    message += " (OutputFilename at StopRecording is not applied: name it at StartRecording)";
    renamed = true;
  }
  // Slicer's Plus Remote shows (and offers for reconstruction) the file its message ends with, as
  // PlusServer's ends with its one file: the recording's own name last.
  if (!files.empty() && (files.size() > 1 || renamed)) {
    message += "; recording " + files.front().path;
  }
  return CommandReply::Success(message, std::move(parameters));
}

}  // namespace

std::string StampedFilename(const std::string& base, double when_s) {
  const std::time_t seconds = static_cast<std::time_t>(when_s);
  std::tm local{};
  localtime_r(&seconds, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "_%Y%m%d_%H%M%S", &local);
  for (const std::string extension :
       {".igs.mha", ".igs.mhd", ".igs.nrrd", ".mha", ".mhd", ".nrrd"}) {
    if (EndsWith(base, extension)) {
      return base.substr(0, base.size() - extension.size()) + stamp +
             base.substr(base.size() - extension.size());
    }
  }
  return base + stamp;
}

void AddCaptureCommands(CommandDispatcher* dispatcher, std::vector<CaptureControl> captures) {
  auto shared = std::make_shared<const std::vector<CaptureControl>>(std::move(captures));
  dispatcher->Add("StartRecording", [shared](const RemoteCommand& command) {
    std::string error;
    const CaptureControl* capture = Find(shared, command, &error);
    return capture ? Start(*capture, command) : CommandReply::Failure(error);
  });
  dispatcher->Add("StopRecording", [shared](const RemoteCommand& command) {
    std::string error;
    const CaptureControl* capture = Find(shared, command, &error);
    return capture ? Stop(*capture, command) : CommandReply::Failure(error);
  });
}

}  // namespace emtrust
