#pragma once

#include <array>
#include <limits>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"
#include "Core/Tracking/Roc.h"
#include "Report/EstimatorTable.h"
#include "Report/ResultLog.h"
#include "Report/TruthTrack.h"

namespace emtrust {

// One status over time, as the distrust plot draws it.
struct StatusPoint {
  double time_s = 0.0;
  TrustState state = TrustState::kUnknown;
  double distrust = 0.0;       // NaN when not known
  double tipError_mm = 0.0;    // true error of TipToTracker; NaN without truth or tip
  double shownError_mm = 0.0;  // true error of the tip shown; NaN without truth or tip
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();  // with a bending model
};

// A run of the bridge judged against the simulator's truth, in the layout of Feuerstein et al.
// 2008, Table 1: an EM sample counts as erroneous when its tip is more than the error limit from
// the truth, and as flagged when it is DISTORTED (or CORRECTED by the fused tip). UNKNOWN samples
// are in neither.
struct RunEvaluation {
  DetectionTable table;
  // The same samples flagged by δ above the calibration's threshold (where the tip's own
  // distrust sets the state, `table` is its table, and this is δ's).
  DetectionTable deltaTable;
  std::array<long, 4> statusCounts{};  // status messages by TrustState
  long samplesWithoutTruth = 0;        // OK or DISTORTED samples with a tip but no truth
  // Frames the vision-based correction corrected: the tip of the EM sample before, and the
  // corrected one, against the truth at the frame's time.
  ErrorStatistics visionBefore;
  ErrorStatistics visionAfter;
  std::vector<StatusPoint> points;
  // The samples of the table with their distrust, for the ROC (Table 2).
  std::vector<ScoredError> scored;
  // With a bending calibration: every estimate's error (EstimatorTable) and the tip's distrust
  // for its own ROC.
  EstimatorTable estimators;
  std::vector<ScoredError> scoredByTip;
};

// `truth` may be nullptr (a real setup): then only the counts and the distrust are known.
RunEvaluation EvaluateRun(const std::vector<ResultRow>& rows, const TruthTrack* truth,
                          double errorLimit_mm = 2.0,
                          double deltaThreshold = std::numeric_limits<double>::quiet_NaN());

}  // namespace emtrust
