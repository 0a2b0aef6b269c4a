#include "Pipeline/RecordingSignal.h"

#include "Core/Geometry/InputError.h"
#include "Core/Temporal/TransformPath.h"

namespace emtrust {

MotionSignal TransformSignalOf(const Sequence& recording, const std::string& source,
                               const std::string& name, int* skipped, std::string* derivation) {
  TransformPath transformPath;
  try {
    transformPath = FindTransformPath(name, recording.TransformNames());
  } catch (const InputError& error) {
    throw InputError(source + ": " + error.what());
  }
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  times.reserve(recording.frameCount());
  positions.reserve(recording.frameCount());
  for (const SequenceFrame& frame : recording.frames()) {
    const auto transform = Evaluate(transformPath, [&](const std::string& stored) {
      const SequenceTransform* t = FindTransform(frame, stored);
      return t != nullptr && t->status == TransformStatus::kOk ? &t->matrix : nullptr;
    });
    if (!transform || !transform->allFinite()) {
      ++*skipped;
      continue;
    }
    times.push_back(frame.timestamp_s);
    positions.push_back(transform->topRightCorner<3, 1>());
  }
  if (positions.size() < 2) {
    throw InputError(source, name, "valid in at least 2 frames", std::to_string(positions.size()));
  }
  if (derivation != nullptr) {
    *derivation = transformPath.steps.size() > 1 ? transformPath.Describe() : std::string();
  }
  return PrincipalAxisSignal(times, positions);
}

}  // namespace emtrust
