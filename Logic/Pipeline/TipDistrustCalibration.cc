#include "Pipeline/TipDistrustCalibration.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust {
namespace {

// Every sample's result with the estimator, warnings dropped (the caller's own pass over the
// same recording reports them).
std::vector<SampleResult> Run(const Sequence& recording, const DistrustSettings& distrust,
                              const TipEstimatorSettings& tip, const std::string& sourceName) {
  RecordingDetector detector(distrust, sourceName);
  detector.SetTipEstimator(tip);
  std::vector<SampleResult> samples;
  detector.Run(
      recording,
      [&](const FrameDetection& detection) {
        if (detection.sample.hasModel) samples.push_back(detection.sample);
      },
      [](const std::string&) {});
  return samples;
}

double Quantile(std::vector<double> values, double fraction) {
  const std::size_t k = std::min(values.size() - 1, std::size_t(fraction * double(values.size())));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

}  // namespace

TipDistrustCalibration CalibrateTipDistrust(const Sequence& recording,
                                            const DistrustSettings& distrust,
                                            TipEstimatorSettings tip, double falseAlarmRate,
                                            const std::string& sourceName) {
  tip.source = DistrustSource::kShaft;  // the states do not matter here
  std::vector<SampleResult> samples = Run(recording, distrust, tip, sourceName);
  const double needed = std::max(50.0, std::ceil(1.0 / falseAlarmRate));
  if (double(samples.size()) < needed) {
    throw InputError(sourceName, "TipToEmTracker with ShaftBodyToTracker and EmBodyToTracker",
                     "at least " + std::to_string(long(needed)) +
                         " samples to set the tip distrust's threshold at a false-alarm rate of " +
                         std::to_string(falseAlarmRate),
                     std::to_string(samples.size()));
  }
  double position = 0.0, rotation = 0.0;
  for (const SampleResult& s : samples) {
    position += s.modelResidual_mm * s.modelResidual_mm;
    rotation += s.modelResidual_deg * s.modelResidual_deg;
  }
  TipDistrustCalibration result;
  result.noise_mm = std::sqrt(1.5 * position / double(samples.size()));
  result.noise_deg = std::sqrt(1.5 * rotation / double(samples.size()));
  tip.fit.noise_mm = result.noise_mm;
  tip.fit.noise_deg = result.noise_deg;
  samples = Run(recording, distrust, tip, sourceName);
  std::vector<double> distrusts;
  for (const SampleResult& s : samples) distrusts.push_back(s.tipDistrust_mm);
  result.threshold_mm = Quantile(distrusts, 1.0 - falseAlarmRate);
  result.samples = long(samples.size());
  return result;
}

}  // namespace emtrust
