#include "Core/Tracking/TipEstimator.h"

#include <cstring>

namespace emtrust {
namespace {

// A warm-started fit this far above noise (χ² of 4 degrees of freedom: p ≈ 1e-20) is tried again
// from a cold start.
constexpr double kColdRestartChiSquare = 100.0;

// A fit's say in the fused bending: its information, discounted by how far its χ² (4 degrees of
// freedom: six residuals, two fitted) is above what noise alone gives.
Eigen::Matrix2d Weight(const TipModelFit& fit) {
  return fit.information / (1.0 + fit.chiSquare / 4.0);
}

TipModelFitSettings WithNoise(TipModelFitSettings fit, double noise_mm, double noise_deg) {
  fit.noise_mm = noise_mm;
  fit.noise_deg = noise_deg;
  return fit;
}

}  // namespace

bool ParseDistrustSource(const char* text, DistrustSource* source) {
  if (std::strcmp(text, "Shaft") == 0) {
    *source = DistrustSource::kShaft;
  } else if (std::strcmp(text, "Tip") == 0) {
    *source = DistrustSource::kTip;
  } else {
    return false;
  }
  return true;
}

const char* ToString(DistrustSource source) {
  return source == DistrustSource::kShaft ? "Shaft" : "Tip";
}

TipEstimator::TipEstimator(const TipEstimatorSettings& settings)
    : settings_(settings),
      redundancyFit_(WithNoise(settings.fit, settings.fit.noise_mm * settings.redundancyNoiseFactor,
                               settings.fit.noise_deg * settings.redundancyNoiseFactor)),
      visionFit_(WithNoise(settings.fit, settings.visionNoise_mm, settings.visionNoise_deg)) {}

void TipEstimator::Update(SampleResult* sample, const Rigid3* tipVisionToTracker) {
  sample->hasModel = false;
  if (!sample->hasTip || sample->state == TrustState::kUnknown) return;
  const Rigid3& shaft = sample->shaftCalibratedToTracker;
  const bool warm = warm_ && sample->time_s - previousTime_s_ <= settings_.maxWarmStartGap_s;
  const Bending start =
      warm ? previous_ : BendingFromRotation(settings_.fit, shaft, sample->tipToTracker);

  TipModelFit raw;
  FitTipModel(settings_.fit, shaft, sample->tipToTracker, start, &raw);
  if (warm && raw.chiSquare > kColdRestartChiSquare) {
    // The tip may have moved far since the previous sample (a gap, a fast turn of a wheel):
    // the start from its rotation alone, kept when it fits better.
    TipModelFit cold;
    FitTipModel(settings_.fit, shaft, sample->tipToTracker,
                BendingFromRotation(settings_.fit, shaft, sample->tipToTracker), &cold);
    if (cold.chiSquare < raw.chiSquare) raw = cold;
  }
  TipModelFit redundancy;
  FitTipModel(redundancyFit_, shaft, sample->tipRedundToTracker, raw.bending, &redundancy);
  Eigen::Matrix2d information = Weight(raw) + Weight(redundancy);
  Eigen::Vector2d weighted =
      Weight(raw) * Eigen::Vector2d(raw.bending.a_rad, raw.bending.b_rad) +
      Weight(redundancy) * Eigen::Vector2d(redundancy.bending.a_rad, redundancy.bending.b_rad);
  if (tipVisionToTracker != nullptr) {
    TipModelFit vision;
    FitTipModel(visionFit_, shaft, *tipVisionToTracker, raw.bending, &vision);
    information += Weight(vision);
    weighted += Weight(vision) * Eigen::Vector2d(vision.bending.a_rad, vision.bending.b_rad);
  }
  const Eigen::Vector2d fused = information.ldlt().solve(weighted);

  sample->hasModel = true;
  sample->tipModelToTracker = raw.tipModelToTracker;
  sample->modelResidual_mm = raw.residual_mm;
  sample->modelResidual_deg = raw.residual_deg;
  sample->tipFusedToTracker = shaft * TipToShaftOf(settings_.fit.model, {fused[0], fused[1]});
  sample->tipDistrust_mm =
      (sample->tipFusedToTracker.translation() - sample->tipToTracker.translation()).norm();
  if (settings_.source == DistrustSource::kTip) {
    sample->state =
        sample->tipDistrust_mm > settings_.threshold_mm ? TrustState::kDistorted : TrustState::kOk;
  }
  if (sample->state == TrustState::kDistorted) sample->state = TrustState::kCorrected;
  warm_ = true;
  previousTime_s_ = sample->time_s;
  previous_ = raw.bending;
}

}  // namespace emtrust
