#include "RecordingInput.h"

#include <algorithm>
#include <cstdio>

#include "Core/Geometry/InputError.h"
#include "Pipeline/RecordedPose.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust::cli {

void Warn(const char* verb, const std::string& message) {
  std::fprintf(stderr, "emtrust %s: %s\n", verb, message.c_str());
}

Sequence ReadRecording(const std::string& path, const char* verb) {
  Sequence recording = OpenRecording(path, verb).TakeWithoutPixels();
  return recording;
}

SequenceStream OpenRecording(const std::string& path, const char* verb) {
  SequenceStream recording(path);
  Warn(verb, path + ": " + std::to_string(recording.frameCount()) + " frames");
  return recording;
}

bool Holds(const Sequence& recording, const char* name) {
  const std::vector<std::string> names = recording.TransformNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

void RequireTransforms(const Sequence& recording, const std::string& path,
                       const std::vector<std::string>& required) {
  for (const SequenceFrame& frame : recording.frames()) {
    const bool complete = std::all_of(required.begin(), required.end(), [&](const std::string& n) {
      return FindTransform(frame, n) != nullptr;
    });
    if (complete) return;
  }
  std::string wanted, held;
  for (const std::string& name : required) wanted += (wanted.empty() ? "" : ", ") + name;
  for (const std::string& name : recording.TransformNames()) {
    held += (held.empty() ? "" : ", ") + name;
  }
  throw InputError(path, "transforms", "frames with " + wanted,
                   held.empty() ? "no transforms at all" : "only " + held);
}

namespace {

bool RigidPose(const SequenceFrame& frame, std::size_t index, const char* name,
               const std::string& path, Rigid3* pose) {
  std::string problem;
  const TransformStatus status = RecordedPose(frame, index, name, path, pose, &problem);
  if (!problem.empty()) Warn("calibrate", problem + "; frame skipped");
  return problem.empty() && IsValid(status);
}

}  // namespace

std::vector<HandEyeStation> StationsOf(const Sequence& recording, const std::string& path,
                                       int* skipped, const char* body, const char* sensor) {
  std::vector<HandEyeStation> stations;
  *skipped = 0;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const SequenceFrame& frame = recording.frame(i);
    HandEyeStation station;
    if (RigidPose(frame, i, body, path, &station.shaftBodyToTracker) &&
        RigidPose(frame, i, names::kEmBodyToTracker, path, &station.emBodyToTracker) &&
        RigidPose(frame, i, sensor, path, &station.shaftToEmTracker)) {
      stations.push_back(station);
    } else {
      ++*skipped;
    }
  }
  return stations;
}

}  // namespace emtrust::cli
