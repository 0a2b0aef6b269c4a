#pragma once

#include <limits>
#include <string>

#include "Report/RunEvaluation.h"

namespace emtrust {

struct DistrustPlotLimits {
  double threshold = 0.0;      // the calibration's DistrustThreshold
  double errorLimit_mm = 2.0;  // the error limit of the evaluation
  // With a bending calibration whose tip distrust sets the state: its threshold (else NaN).
  double tipThreshold_mm = std::numeric_limits<double>::quiet_NaN();
};

// Writes a PNG of distrust over time (left axis) with the threshold, the true tip error (right
// axis, mm) with the error limit when the truth is known, and a strip under the plot in the
// colour of each status (green OK, red DISTORTED, yellow CORRECTED, grey UNKNOWN). Throws
// std::runtime_error naming `path` when it cannot be written.
void WriteDistrustPlot(const RunEvaluation& evaluation, const DistrustPlotLimits& limits,
                       const std::string& path);

}  // namespace emtrust
