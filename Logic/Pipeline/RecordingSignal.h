#pragma once

#include <string>

#include "Core/Temporal/MotionSignal.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// The principal-axis position signal of transform `name` over a recording, for temporal
// calibration: `name` may be stored, stored inverted, or composed through a common frame
// (FindTransformPath). Frames where a needed transform is missing, not OK or not finite are
// counted in `skipped`. `*derivation` (when given) says how `name` was computed, empty when it is
// stored as such. Throws InputError naming `source` when `name` cannot be found or is valid in
// fewer than 2 frames.
MotionSignal TransformSignalOf(const Sequence& recording, const std::string& source,
                               const std::string& name, int* skipped,
                               std::string* derivation = nullptr);

}  // namespace emtrust
