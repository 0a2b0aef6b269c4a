#pragma once

#include <string>
#include <vector>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// Where the vision-based correction looks for the tip of an EM sample (issue 21). With a bending
// calibration, around the fused tip — under metal its error is a fraction of the raw tip's — or
// where there is none around the estimates' guess (SampleResult::tipSearchToTracker), with a
// margin of four of its σ, at least kMinTipSearchMargin_mm: the edges of a rod near the tip,
// which a 10 mm margin around the raw tip lets in (7–23 mm RMS on the paper protocol), stay
// out. Where that margin would exceed kMaxTipSearchMargin_mm, nowhere: measured on the paper
// protocol (seed 1, two-section tip), corrections searched within 6 mm were 0.8–1.5 mm RMS and
// never 5 mm off, those searched wider 5–6 mm RMS, a quarter of them over 5 mm off. Without a
// bending calibration, around the raw tip with the corrector's own margin (the paper's).
struct TipSearch {
  bool search = true;
  Rigid3 tipFromRaw = Rigid3::Identity();  // left-multiplied onto the raw tip: fused · raw⁻¹
  double margin_mm = 10.0;
};
inline constexpr double kMinTipSearchMargin_mm = 2.5;
inline constexpr double kMaxTipSearchMargin_mm = 6.0;

TipSearch TipSearchOf(const SampleResult& sample, double rawMargin_mm);

// Where to look for the tip of each frame of a recording with a shaft-sensor sample, from a pass
// of the detector with the tip estimator and no vision (the vision tip joins the fusion only in
// the pass after it): indexed by the recording's frame, the raw tip's search elsewhere.
std::vector<TipSearch> RecordingTipSearches(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            const TipEstimatorSettings& tip, double rawMargin_mm,
                                            const std::string& sourceName);

}  // namespace emtrust
