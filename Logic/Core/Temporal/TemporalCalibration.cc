#include "Core/Temporal/TemporalCalibration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust {
namespace {

// A signal sampled at grid points first * h, (first + 1) * h, ... of absolute time, so that a
// lag of k steps is an index shift and no interpolation happens inside the search.
struct GridSignal {
  std::int64_t first = 0;
  std::vector<double> value;
};

void Validate(const MotionSignal& signal, const char* role,
              const TemporalCalibrationOptions& options) {
  const std::string where = std::string(role) + " stream";
  const std::size_t n = signal.time_s.size();
  if (signal.value.size() != n) {
    throw InputError(where, "values", std::to_string(n), std::to_string(signal.value.size()));
  }
  const int minimum = std::max(2, options.minimumSamples);
  if (static_cast<int>(n) < minimum) {
    throw InputError(where, "samples", "at least " + std::to_string(minimum), std::to_string(n));
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(signal.time_s[i] >= signal.time_s[i - 1])) {
      throw InputError(where, "timestamp of sample " + std::to_string(i),
                       "not before the previous one (" + FormatNumber(signal.time_s[i - 1]) + ")",
                       FormatNumber(signal.time_s[i]));
    }
  }
  const double threshold =
      signal.unit == "px" ? options.minimumMotion_px : options.minimumMotion_mm;
  const double rms = RmsAboutMean(signal.value);
  if (!(rms >= threshold)) {
    throw InputError(where, "motion along the principal axis (RMS)",
                     "at least " + FormatNumber(threshold) + " " + signal.unit +
                         ": move the tracked transducer up and down",
                     FormatNumber(rms) + " " + signal.unit);
  }
}

// Linear interpolation onto the grid, then zero mean and unit RMS.
GridSignal Resample(const MotionSignal& signal, double step_s) {
  const std::vector<double>& t = signal.time_s;
  GridSignal grid;
  grid.first = static_cast<std::int64_t>(std::ceil(t.front() / step_s));
  const auto last = static_cast<std::int64_t>(std::floor(t.back() / step_s));
  grid.value.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, last - grid.first + 1)));
  std::size_t j = 0;
  for (std::int64_t k = grid.first; k <= last; ++k) {
    const double time = static_cast<double>(k) * step_s;
    while (j + 2 < t.size() && t[j + 1] < time) ++j;
    const double span = t[j + 1] - t[j];
    const double fraction = span > 0.0 ? std::clamp((time - t[j]) / span, 0.0, 1.0) : 0.0;
    grid.value.push_back(signal.value[j] + fraction * (signal.value[j + 1] - signal.value[j]));
  }
  double mean = 0.0;
  for (double v : grid.value) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(1, grid.value.size()));
  double squares = 0.0;
  for (double& v : grid.value) {
    v -= mean;
    squares += v * v;
  }
  const double rms =
      std::sqrt(squares / static_cast<double>(std::max<std::size_t>(1, grid.value.size())));
  if (rms > 0.0) {
    for (double& v : grid.value) v /= rms;
  }
  return grid;
}

struct LagScore {
  double correlation = 0.0;  // signed Pearson correlation over the overlap
  double rmsDifference = 0.0;
  std::int64_t overlap = 0;  // samples
  bool valid = false;
};

// Compares fixed(t) with moving(t + lag * h) over the samples both have.
LagScore Score(const GridSignal& fixed, const GridSignal& moving, std::int64_t lag,
               std::int64_t minimumOverlap) {
  const auto nf = static_cast<std::int64_t>(fixed.value.size());
  const auto nm = static_cast<std::int64_t>(moving.value.size());
  const std::int64_t shift = fixed.first + lag - moving.first;  // moving index of fixed index 0
  const std::int64_t begin = std::max<std::int64_t>(0, -shift);
  const std::int64_t end = std::min(nf, nm - shift);
  LagScore score;
  score.overlap = std::max<std::int64_t>(0, end - begin);
  if (score.overlap < std::max<std::int64_t>(minimumOverlap, 2)) return score;
  double sf = 0.0, sm = 0.0, sff = 0.0, smm = 0.0, sfm = 0.0;
  const double* f = fixed.value.data();
  const double* m = moving.value.data() + shift;
  for (std::int64_t i = begin; i < end; ++i) {
    sf += f[i];
    sm += m[i];
    sff += f[i] * f[i];
    smm += m[i] * m[i];
    sfm += f[i] * m[i];
  }
  const double n = static_cast<double>(score.overlap);
  const double denominator = (n * sff - sf * sf) * (n * smm - sm * sm);
  if (!(denominator > 0.0)) return score;
  score.correlation = (n * sfm - sf * sm) / std::sqrt(denominator);
  // Both normalised over the overlap, fixed − sign·moving has mean square 2 (1 − |r|).
  score.rmsDifference = std::sqrt(std::max(0.0, 2.0 * (1.0 - std::abs(score.correlation))));
  score.valid = true;
  return score;
}

struct LagSearch {
  const GridSignal& fixed;
  const GridSignal& moving;
  std::int64_t maxLag;
  std::int64_t minimumOverlap;
  double step_s;

  // Best |correlation| among lags first, first + step, ... <= last (within ±maxLag).
  std::int64_t Best(std::int64_t first, std::int64_t last, std::int64_t step) const {
    std::int64_t best = 0;
    double bestScore = -1.0;
    for (std::int64_t lag = std::max(first, -maxLag); lag <= std::min(last, maxLag); lag += step) {
      const LagScore score = Score(fixed, moving, lag, minimumOverlap);
      if (score.valid && std::abs(score.correlation) > bestScore) {
        bestScore = std::abs(score.correlation);
        best = lag;
      }
    }
    if (bestScore < 0.0) {
      throw InputError("fixed and moving streams", "overlap",
                       "at least " + FormatNumber(static_cast<double>(minimumOverlap) * step_s) +
                           " s of common time at some lag within the search range",
                       "none");
    }
    return best;
  }
};

// Sub-step position of the peak from a parabola through the best score and its neighbours.
double ParabolicOffset(const LagSearch& search, std::int64_t best) {
  if (std::abs(best) >= search.maxLag) return 0.0;
  const auto at = [&](std::int64_t lag) {
    const LagScore s = Score(search.fixed, search.moving, lag, search.minimumOverlap);
    return s.valid ? std::abs(s.correlation) : std::numeric_limits<double>::quiet_NaN();
  };
  const double left = at(best - 1), centre = at(best), right = at(best + 1);
  const double curvature = left - 2.0 * centre + right;
  if (!(curvature < 0.0)) return 0.0;
  return std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
}

}  // namespace

TemporalCalibrationResult CalibrateTemporal(const MotionSignal& fixed, const MotionSignal& moving,
                                            const TemporalCalibrationOptions& options) {
  if (!(options.resolution_s > 0.0) || !(options.maxLag_s >= 0.0) ||
      !(options.coarseStep_s >= options.resolution_s)) {
    throw InputError("temporal calibration options", "resolution, coarse step and range",
                     "0 < resolution <= coarse step, range >= 0", "other values");
  }
  Validate(fixed, "fixed", options);
  Validate(moving, "moving", options);
  const double h = options.resolution_s;
  const GridSignal fixedGrid = Resample(fixed, h);
  const GridSignal movingGrid = Resample(moving, h);
  const LagSearch search{fixedGrid, movingGrid, std::llround(options.maxLag_s / h),
                         std::llround(options.minimumOverlap_s / h), h};
  const std::int64_t coarse = std::max<std::int64_t>(1, std::llround(options.coarseStep_s / h));

  std::int64_t best = search.Best(-search.maxLag, search.maxLag, coarse);
  best = search.Best(best - coarse, best + coarse, 1);
  const LagScore score = Score(fixedGrid, movingGrid, best, search.minimumOverlap);

  TemporalCalibrationResult result;
  result.movingLag_s = (static_cast<double>(best) + ParabolicOffset(search, best)) * h;
  result.correlation = std::abs(score.correlation);
  result.rmsDifference = score.rmsDifference;
  result.signFlipped = score.correlation < 0.0;
  result.overlap_s = static_cast<double>(score.overlap) * h;
  result.fixedSamples = static_cast<int>(fixed.time_s.size());
  result.movingSamples = static_cast<int>(moving.time_s.size());
  if (std::abs(best) > search.maxLag - coarse) {
    result.reliable = false;
    result.warning = "the best lag " + FormatNumber(result.movingLag_s) +
                     " s is at the edge of the search range ±" + FormatNumber(options.maxLag_s) +
                     " s: the true lag may lie outside it; widen the range";
  } else if (result.correlation < options.minimumCorrelation) {
    result.reliable = false;
    result.warning = "weak correlation " + FormatNumber(result.correlation) + " (below " +
                     FormatNumber(options.minimumCorrelation) +
                     "): the streams may not show the "
                     "same motion";
  }
  return result;
}

}  // namespace emtrust
