#pragma once

#include <string>

#include "Core/Temporal/MotionSignal.h"

namespace emtrust {

// Sign convention (the one of PLUS's vtkPlusTemporalCalibrationAlgo, whose GetMovingLagSec
// result fCal used to call TrackerLagSec): MovingLag_s is the time by which the moving stream
// LAGS the fixed one. It is the L that best matches fixed(t) with moving(t + L): an event that
// the fixed stream stamps at t the moving stream stamps at t + L, so L > 0 means the moving
// stream's timestamps are late and L < 0 that they are early. Shifting the moving recording's
// timestamps by +0.1 s therefore adds +0.1 s to MovingLag_s.
//
// How PLUS applies it: a buffer item's global timestamp is its local timestamp plus the
// device's LocalTimeOffsetSec (StreamBufferItem::GetFilteredTimestamp: global = local +
// offset), and fCal's TemporalCalibrationToolbox sets the moving device's offset to
// (its current LocalTimeOffsetSec - MovingLag_s). So the correction is
//   LocalTimeOffsetSec(moving, new) = LocalTimeOffsetSec(moving, during recording) - MovingLag_s.

struct TemporalCalibrationOptions {
  double maxLag_s = 0.5;          // the lag is searched in [-maxLag_s, +maxLag_s]
  double resolution_s = 0.001;    // resampling step and final lag step
  double coarseStep_s = 0.010;    // first pass; the second searches ±coarseStep_s around its best
  int minimumSamples = 20;        // per stream
  double minimumOverlap_s = 2.0;  // of the two streams at any tried lag
  double minimumMotion_mm = 1.0;  // RMS of a mm signal about its mean
  double minimumMotion_px = 1.0;  // RMS of a px signal about its mean
  double minimumCorrelation = 0.8;  // below it the result is flagged unreliable
};

struct TemporalCalibrationResult {
  double movingLag_s = 0.0;    // see the sign convention above
  double correlation = 0.0;    // normalised (Pearson) correlation at the optimum, in [0, 1]
  double rmsDifference = 0.0;  // RMS of fixed - sign * moving, aligned, each normalised
                               // over the overlap
  bool signFlipped = false;    // the moving signal matched best when negated
  double overlap_s = 0.0;      // common time span at the optimum
  int fixedSamples = 0;
  int movingSamples = 0;
  bool reliable = true;
  std::string warning;  // why the result is not reliable; empty when it is
};

// Finds the lag of `moving` relative to `fixed`: both are resampled every resolution_s on one
// grid of absolute time and normalised (zero mean, unit RMS); then the lag maximising the
// absolute correlation over their overlap is found on a coarse grid, then at resolution_s
// around it, then to sub-step precision by a parabola through the three best scores.
// Throws InputError, naming the stream and the reason, for a stream with too few samples,
// decreasing timestamps or too little motion, or when the streams never overlap long enough.
// An optimum at the edge of the search range or a weak correlation is returned with
// reliable = false and a warning.
TemporalCalibrationResult CalibrateTemporal(const MotionSignal& fixed, const MotionSignal& moving,
                                            const TemporalCalibrationOptions& options = {});

}  // namespace emtrust
