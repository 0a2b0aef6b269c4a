#include "Pipeline/RecordedPose.h"

namespace emtrust {

TransformStatus RecordedPose(const SequenceFrame& frame, std::size_t index, const char* name,
                             const std::string& source, Rigid3* pose, std::string* problem) {
  problem->clear();
  const SequenceTransform* transform = FindTransform(frame, name);
  if (transform == nullptr) return TransformStatus::kMissing;
  if (!IsValid(transform->status)) return transform->status;
  RigidCheck check;
  const RigidTolerance tolerance;
  if (TryMakeRigid(transform->matrix, tolerance, pose, &check)) return transform->status;
  *problem = source + ": frame " + std::to_string(index) + ": " + name +
             "Transform: expected a rigid transform, got a matrix whose " +
             Describe(check, tolerance);
  return TransformStatus::kInvalid;
}

}  // namespace emtrust
