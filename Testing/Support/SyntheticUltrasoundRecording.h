#pragma once

#include "IO/Sequence/Sequence.h"
#include "Support/SyntheticSingleWall.h"

namespace emtrust::testing {

// A single-wall calibration recording with rendered B-scans (UltrasoundRenderer), as a PLUS
// sequence file holds it: `views` membrane views held for `framesPerView` frames, then the
// accuracy check — a bead in each of 5 regions of the image from 4 further held poses, with the
// membrane taken out of the bath. Per frame: TipToEmTracker (measured, with `emNoise`), for the
// check frames TargetToEmTracker (the bead's true position) and the field Phase (calibration
// or check). 20 frames a second.
Sequence MakeUltrasoundCalibrationRecording(const SingleWallSetup& setup, Random& random, int views,
                                            int framesPerView, const TrackerNoise& emNoise);

}  // namespace emtrust::testing
