#include "Pipeline/TipSearch.h"

#include <algorithm>

#include "Pipeline/RecordingDetector.h"

namespace emtrust {

TipSearch TipSearchOf(const SampleResult& sample, double rawMargin_mm) {
  TipSearch search;
  search.margin_mm = rawMargin_mm;
  if (!sample.hasModel) return search;
  search.tipFromRaw = sample.tipSearchToTracker * sample.tipToTracker.inverse();
  const double wanted_mm = 4.0 * sample.tipSearchSigma_mm;
  search.search = wanted_mm <= kMaxTipSearchMargin_mm;
  // Never wider than the raw tip's margin, never narrower than the least margin (clamp's bounds
  // kept in order when the raw margin is the smaller).
  const double widest_mm =
      std::max(kMinTipSearchMargin_mm, std::min(rawMargin_mm, kMaxTipSearchMargin_mm));
  search.margin_mm = std::clamp(wanted_mm, kMinTipSearchMargin_mm, widest_mm);
  return search;
}

std::vector<TipSearch> RecordingTipSearches(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            const TipEstimatorSettings& tip, double rawMargin_mm,
                                            const std::string& sourceName) {
  // A frame the detector does not evaluate (no shaft sample) has no tip to search around.
  std::vector<TipSearch> searches(recording.frameCount(),
                                  TipSearch{false, Rigid3::Identity(), rawMargin_mm});
  RecordingDetector detector(distrust, sourceName);
  detector.SetTipEstimator(tip);
  detector.Run(
      recording,
      [&](const FrameDetection& detection) {
        searches[detection.frameIndex] = TipSearchOf(detection.sample, rawMargin_mm);
      },
      [](const std::string&) {});  // the caller's own pass reports them
  return searches;
}

}  // namespace emtrust
