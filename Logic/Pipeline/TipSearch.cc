#include "Pipeline/TipSearch.h"

#include <algorithm>

#include "Pipeline/RecordingDetector.h"

namespace emtrust {

TipSearch TipSearchOf(const SampleResult& sample, double rawMargin_mm) {
  TipSearch search;
  search.margin_mm = rawMargin_mm;
  if (!sample.hasFused) return search;
  search.tipFromRaw = sample.tipFusedToTracker * sample.tipToTracker.inverse();
  search.margin_mm =
      std::clamp(4.0 * sample.tipFusedSigma_mm, kMinTipSearchMargin_mm, rawMargin_mm);
  return search;
}

std::vector<TipSearch> RecordingTipSearches(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            const TipEstimatorSettings& tip, double rawMargin_mm,
                                            const std::string& sourceName) {
  std::vector<TipSearch> searches(recording.frameCount(),
                                  TipSearch{Rigid3::Identity(), rawMargin_mm});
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
