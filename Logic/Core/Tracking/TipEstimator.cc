#include "Core/Tracking/TipEstimator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "Core/Tracking/ChiSquare.h"

namespace emtrust {
namespace {

enum InputIndex { kRaw, kRedundancy, kVision, kInputCount };
static_assert(kInputCount == 3);

// A fit's say in the fused bending: its information, discounted by how far its χ² (4 degrees of
// freedom: six residuals, two fitted) is above what noise alone gives.
Eigen::Matrix2d Weight(const TipModelFit& fit) {
  return fit.information / (1.0 + fit.chiSquare / 4.0);
}

Eigen::Vector2d AsVector(const Bending& bending) { return {bending.a_rad, bending.b_rad}; }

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
      search_(settings.fit),
      fitLimit_(ChiSquareQuantile(4, 1.0 - settings.fitRejectionRate)),
      rotationLimit_(ChiSquareQuantile(3, 1.0 - settings.fitRejectionRate)) {
  for (std::size_t k = 1; k < consistencyLimit_.size(); ++k)
    consistencyLimit_[k] = ChiSquareQuantile(2 * int(k), 1.0 - settings.fitRejectionRate);
}

void TipEstimator::FitInput(const Rigid3& shaft, const Rigid3& tip, const Bending* warm,
                            const FitNoise& noise, Input* input) const {
  search_.Fit(shaft, tip, warm, noise, &input->fit);
  input->fits = input->fit.chiSquare <= fitLimit_ && input->fit.rotationChiSquare <= rotationLimit_;
  // Bent further than the sweep went: the nearest pose is on the range's edge, and the measured
  // rotation is a bending (no turn about the section's axis beyond the test's) out of the range.
  input->beyondRange = !input->fits && input->fit.onRangeEdge &&
                       BendingBeyondRange(settings_.fit, shaft, tip, noise, rotationLimit_);
}

FitNoise TipEstimator::RedundancyNoise(const SampleResult& sample) const {
  const Rigid3 correction = sample.tipRedundToTracker * sample.tipToTracker.inverse();
  const double moved_mm =
      (sample.tipRedundToTracker.translation() - sample.tipToTracker.translation()).norm();
  const double turned_deg = RotationAngle(correction) * 180.0 / M_PI;
  const double k = settings_.redundancyCorrectionShare;
  const double f = settings_.redundancyNoiseFactor;
  return {std::hypot(f * settings_.fit.noise_mm, k * moved_mm),
          std::hypot(f * settings_.fit.noise_deg, k * turned_deg)};
}

bool TipEstimator::Fuse(Input* inputs, int count, Eigen::Vector2d* bending,
                        Eigen::Matrix2d* covariance) const {
  for (;;) {
    const int used = Mean(inputs, count, true, bending, covariance);
    if (used == 0) return false;
    // The estimates' spread about their fusion, against what their noise allows: χ² of
    // 2 (used − 1) degrees of freedom. Beyond it the estimate that disagrees most is dropped.
    double spread = 0.0, worst = -1.0;
    int worstInput = 0;
    for (int k = 0; k < count; ++k) {
      if (!inputs[k].used) continue;
      const Eigen::Vector2d off = AsVector(inputs[k].fit.bending) - *bending;
      const double disagreement = off.dot(Weight(inputs[k].fit) * off);
      spread += disagreement;
      if (disagreement > worst) worst = disagreement, worstInput = k;
    }
    if (used == 1 || spread <= consistencyLimit_[std::size_t(used - 1)]) return true;
    inputs[worstInput].used = false;
  }
}

int TipEstimator::Mean(const Input* inputs, int count, bool usedOnly, Eigen::Vector2d* bending,
                       Eigen::Matrix2d* covariance) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  int used = 0;
  for (int k = 0; k < count; ++k) {
    if (usedOnly && !inputs[k].used) continue;
    information += Weight(inputs[k].fit);
    weighted += Weight(inputs[k].fit) * AsVector(inputs[k].fit.bending);
    ++used;
  }
  if (used == 0) return 0;
  *bending = information.ldlt().solve(weighted);
  *covariance = information.inverse();
  return used;
}

double TipEstimator::SigmaOf(const Rigid3& shaft, const Bending& bending,
                             const Eigen::Matrix2d& covariance) const {
  const Eigen::Matrix<double, 3, 2> jacobian = TipPositionJacobian(settings_.fit, shaft, bending);
  // The information's part, and what no information removes: the model's own error and the
  // shaft's optical pose the model stands on.
  const double floor_mm = std::hypot(settings_.modelError_mm, settings_.shaftNoise_mm);
  return std::sqrt((jacobian * covariance * jacobian.transpose()).trace() + floor_mm * floor_mm);
}

bool TipEstimator::FusedTip(Input* inputs, int count, const Rigid3& shaft, Bending* bending,
                            Eigen::Matrix2d* covariance, double* sigma_mm) const {
  for (int k = 0; k < count; ++k) inputs[k].used = inputs[k].fits;
  Eigen::Vector2d fused;
  if (!Fuse(inputs, count, &fused, covariance)) return false;
  *bending = {fused[0], fused[1]};
  *sigma_mm = SigmaOf(shaft, *bending, *covariance);
  return true;
}

TipEstimator::Search TipEstimator::SetSearch(Input* inputs, const Rigid3& shaft,
                                             SampleResult* sample) const {
  // The fused tip of the EM estimates where it is certain enough; else every estimate, each
  // weighted down by its misfit but none left out: a guess to search around, never shown.
  Search search;
  Eigen::Matrix2d covariance;
  search.fused = FusedTip(inputs, kVision, shaft, &search.bending, &covariance, &search.sigma_mm);
  Bending around = search.bending;
  double sigma_mm = search.sigma_mm;
  Eigen::Matrix2d aroundCovariance = covariance;
  if (!search.fused || search.sigma_mm > settings_.maxFusedSigma_mm) {
    Eigen::Vector2d guess;
    Mean(inputs, kVision, false, &guess, &aroundCovariance);
    around = {guess[0], guess[1]};
    sigma_mm = SigmaOf(shaft, around, aroundCovariance);
  }
  sample->tipSearchToTracker = shaft * TipToShaftOf(settings_.fit.model, around);
  sample->tipSearchSigma_mm = sigma_mm;
  search.noise = {sigma_mm, std::sqrt(aroundCovariance.trace()) * 180.0 / M_PI};
  return search;
}

void TipEstimator::Update(SampleResult* sample, const Rigid3* tipVisionToTracker) {
  sample->hasModel = false;
  sample->hasFused = false;
  sample->tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();
  sample->tipFusedSigma_mm = std::numeric_limits<double>::quiet_NaN();
  if (!sample->hasTip || sample->state == TrustState::kUnknown) return;
  const Rigid3& shaft = sample->shaftCalibratedToTracker;
  const bool warm = warm_ && sample->time_s - previousTime_s_ <= settings_.maxWarmStartGap_s;

  Input inputs[kInputCount];
  FitInput(shaft, sample->tipToTracker, warm ? &previous_ : nullptr, NoiseOf(settings_.fit),
           &inputs[kRaw]);
  const Bending& near = inputs[kRaw].fit.bending;
  FitInput(shaft, sample->tipRedundToTracker, &near, RedundancyNoise(*sample),
           &inputs[kRedundancy]);
  const Search searched = SetSearch(inputs, shaft, sample);
  const int count = tipVisionToTracker != nullptr ? kInputCount : kVision;
  if (tipVisionToTracker != nullptr) {
    // The vision correction measures the tip's axis in the image and keeps the rest of the pose
    // it searched around (its position along the axis, its roll): that pose's uncertainty is
    // the vision tip's too, or a wrong guess would confirm itself.
    FitInput(shaft, *tipVisionToTracker, &near,
             {std::hypot(settings_.visionNoise_mm, searched.noise.position_mm),
              std::hypot(settings_.visionNoise_deg, searched.noise.rotation_deg)},
             &inputs[kVision]);
  }

  const TipModelFit& raw = inputs[kRaw].fit;
  sample->hasModel = true;
  sample->tipModelToTracker = raw.tipModelToTracker;
  sample->modelResidual_mm = raw.residual_mm;
  sample->modelResidual_deg = raw.residual_deg;
  sample->tipFitsModel = inputs[kRaw].fits;
  // Where no estimate fits the model, the raw tip's own nearest reachable pose is what says how
  // far off it is.
  sample->tipDistrust_mm = raw.residual_mm;
  Bending bending;
  Eigen::Matrix2d covariance;
  double sigma_mm = std::numeric_limits<double>::quiet_NaN();
  // A fused tip less certain than the limit is no estimate to show or to measure by. Without a
  // vision tip the search's fusion is the sample's.
  const bool fused = count == kVision
                         ? searched.fused
                         : FusedTip(inputs, count, shaft, &bending, &covariance, &sigma_mm);
  if (count == kVision && fused) bending = searched.bending, sigma_mm = searched.sigma_mm;
  if (fused && sigma_mm <= settings_.maxFusedSigma_mm) {
    sample->hasFused = true;
    sample->tipFusedToTracker = shaft * TipToShaftOf(settings_.fit.model, bending);
    sample->tipFusedSigma_mm = sigma_mm;
    sample->tipDistrust_mm =
        (sample->tipFusedToTracker.translation() - sample->tipToTracker.translation()).norm();
  }
  SetState(inputs[kRaw], sigma_mm, sample);
  warm_ = true;
  previousTime_s_ = sample->time_s;
  previous_ = raw.bending;
}

void TipEstimator::SetState(const Input& raw, double fusedSigma_mm, SampleResult* sample) const {
  constexpr std::size_t kSize = sizeof(SampleResult::reason);
  if (settings_.source == DistrustSource::kTip && !raw.fits && raw.beyondRange) {
    // The nearest pose is on the edge of the range: the tip is bent further than the sweep
    // went, where the model cannot say.
    sample->state = TrustState::kUnknown;
    std::snprintf(sample->reason, kSize,
                  "the tip is bent beyond the calibrated range: the model's nearest pose is "
                  "%.0f° and %.1f mm from the measured tip",
                  raw.fit.residual_deg, raw.fit.residual_mm);
    return;
  }
  if (settings_.source == DistrustSource::kTip) {
    // A raw tip where no bending can put it is in error, whatever its distance from the fusion.
    const bool flagged = !raw.fits || sample->tipDistrust_mm > settings_.threshold_mm;
    sample->state = flagged ? TrustState::kDistorted : TrustState::kOk;
  }
  if (sample->state != TrustState::kDistorted) return;
  if (sample->hasFused) {
    sample->state = TrustState::kCorrected;
  } else if (std::isfinite(fusedSigma_mm)) {
    std::snprintf(sample->reason, kSize, "the fused tip is uncertain: σ %.1f mm (limit %.1f mm)",
                  fusedSigma_mm, settings_.maxFusedSigma_mm);
  } else if (!raw.fits) {
    std::snprintf(sample->reason, kSize,
                  "the bending model does not fit this sample: %.0f° and %.1f mm from the "
                  "measured tip",
                  raw.fit.residual_deg, raw.fit.residual_mm);
  }
}

}  // namespace emtrust
