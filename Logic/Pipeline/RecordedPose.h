#pragma once

#include <cstddef>
#include <string>

#include "Core/Geometry/RigidTransform.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// Transform `name` of recorded frame `index` as a rigid pose, and its status: kMissing when the
// frame does not hold it, the recorded status when that is not valid, kInvalid when the matrix
// is not rigid — then `*problem` names `source`, the frame and the field and says what was wrong
// (it is cleared otherwise). Callers decide what a non-rigid pose means for them.
TransformStatus RecordedPose(const SequenceFrame& frame, std::size_t index, const char* name,
                             const std::string& source, Rigid3* pose, std::string* problem);

}  // namespace emtrust
