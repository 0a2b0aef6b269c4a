#pragma once

#include <vector>

#include "IO/Sequence/Sequence.h"
#include "Support/SyntheticRecording.h"

namespace emtrust::testing {

// A tracker-only PLUS sequence of synthetic frames, named as PLUS names them:
// ShaftBodyToTracker, EmBodyToTracker (optical), ShaftToEmTracker, TipToEmTracker (EM), the
// ground truth as ShaftTrueToTracker and TipTrueToTracker, and the per-frame fields
// TipError_mm and Distortion.
Sequence ToSequence(const std::vector<SyntheticFrame>& frames);

}  // namespace emtrust::testing
