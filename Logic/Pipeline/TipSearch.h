#pragma once

#include <string>
#include <vector>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// Where the vision-based correction looks for the tip of an EM sample (issue 21). With a bending
// calibration that fuses a tip, around the fused tip — under metal its error is a fraction of
// the raw tip's — with a margin of four of its σ, at least kMinTipSearchMargin_mm and at most
// the corrector's own: the edges of a rod near the tip, which a 10 mm margin around the raw tip
// lets in, stay out. Otherwise around the raw tip with the corrector's own margin (the paper's).
struct TipSearch {
  Rigid3 tipFromRaw = Rigid3::Identity();  // left-multiplied onto the raw tip: fused · raw⁻¹
  double margin_mm = 10.0;
};
inline constexpr double kMinTipSearchMargin_mm = 2.5;

TipSearch TipSearchOf(const SampleResult& sample, double rawMargin_mm);

// Where to look for the tip of each frame of a recording with a shaft-sensor sample, from a pass
// of the detector with the tip estimator and no vision (the vision tip joins the fusion only in
// the pass after it): indexed by the recording's frame, the raw tip's search elsewhere.
std::vector<TipSearch> RecordingTipSearches(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            const TipEstimatorSettings& tip, double rawMargin_mm,
                                            const std::string& sourceName);

}  // namespace emtrust
