#pragma once

#include <array>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipModelFit.h"

namespace emtrust {

// Which distrust sets a sample's state: the paper's δ of the shaft sensor, or the tip's own.
enum class DistrustSource { kShaft, kTip };
bool ParseDistrustSource(const char* text, DistrustSource* source);  // "Shaft" or "Tip"
const char* ToString(DistrustSource source);

struct TipEstimatorSettings {
  TipModelFitSettings fit;  // the model, its range, and the raw tip's noise against it
  // The redundancy-corrected tip carries the shaft sensor's noise as well as the tip's, and a
  // part of its correction's size: the tip shares the shaft's field error only in part (under
  // a rod near one sensor, hardly at all), so a large correction is an uncertain one.
  double redundancyNoiseFactor = 1.5;
  double redundancyCorrectionShare = 0.5;
  double visionNoise_mm = 2.0;  // the vision correction's, per pose
  double visionNoise_deg = 2.0;
  DistrustSource source = DistrustSource::kTip;
  double threshold_mm = 5.0;  // on TipDistrust_mm, when it sets the state
  double maxWarmStartGap_s = 0.5;
  // An estimate fits the model when its best fit passes the χ² test of its stated noise (4
  // degrees of freedom: six residuals, two fitted) and that of its rotation residual alone
  // (3), each at this false-rejection rate on clean data.
  double fitRejectionRate = 1e-3;
  // A fused tip only when its 1-σ position uncertainty is at most this (and so CORRECTED only
  // then): a less certain one is no estimate to show.
  double maxFusedSigma_mm = 2.0;
  // The model's own error at the tip, RMS (calibrate bending: the sweep's residual beyond the
  // sensors' stated noise): part of every fused tip's σ, since no estimate removes it.
  double modelError_mm = 0.0;
  // The shaft's optical pose (ShaftBodyToTracker · X) at the tip, RMS: the fused tip stands on
  // it (the optical tracker's 0.4 mm per body, and the hand-eye calibration's error).
  double shaftNoise_mm = 0.5;
};

// The per-sample use of the bending model, after the distrust monitor (Feuerstein et al.,
// IEEE TMI 2009, and beyond). Every estimate of the tip — the raw EM tip, the redundancy-
// corrected one and, where a frame gives it, the vision-corrected one — is brought to the
// bending nearest to it from the shaft's optical pose, by a search over the whole calibrated
// range (TipModelSearch). An estimate whose best fit the stated noise cannot explain is left
// out; the others are fused in bending space, each weighted by its fit's information
// discounted by its misfit (1 / (1 + χ²/4)), and estimates that disagree with that fusion
// beyond chance are left out in turn, the worst first. The fused tip is the shaft's optical pose
// through the model at the fused bending, so it is always a reachable pose and needs no past
// samples; its 1-σ uncertainty comes from the fused information, the model's own error (a
// transducer is never exactly one arc) and the shaft's optical pose. The tip's distrust is the
// distance of the raw tip from it: what the evidence says the raw tip is off.
// Allocates nothing.
class TipEstimator {
 public:
  explicit TipEstimator(const TipEstimatorSettings& settings);

  // Fills the bending fields of `sample` (a result of DistrustMonitor::Evaluate) and, with
  // DistrustSource::kTip, its state. A flagged sample becomes CORRECTED only where a fused tip
  // exists (some estimate fits and σ is within the limit); a raw tip the model cannot reach is
  // DISTORTED, or UNKNOWN when it asks for more bending than the calibration covered, with the
  // reason in words.
  // `tipVisionToTracker` may be null.
  void Update(SampleResult* sample, const Rigid3* tipVisionToTracker = nullptr);

  const TipEstimatorSettings& settings() const { return settings_; }
  // What a user may change while it runs (the settings panel): the next sample is judged with
  // this threshold on TipDistrust_mm and this limit on the fused tip's σ.
  void Retune(double threshold_mm, double maxFusedSigma_mm) {
    settings_.threshold_mm = threshold_mm;
    settings_.maxFusedSigma_mm = maxFusedSigma_mm;
  }

 private:
  // One estimate brought to the model.
  struct Input {
    TipModelFit fit;
    bool fits = false;
    bool used = false;
    bool beyondRange = false;
  };
  void FitInput(const Rigid3& shaft, const Rigid3& tip, const Bending* warm, const FitNoise& noise,
                Input* input) const;
  FitNoise RedundancyNoise(const SampleResult& sample) const;
  // The bendings of the first `count` inputs (those used, or all) weighted by their discounted
  // information, and the mean's covariance; how many took part.
  static int Mean(const Input* inputs, int count, bool usedOnly, Eigen::Vector2d* bending,
                  Eigen::Matrix2d* covariance);
  // The 1-σ position uncertainty of the tip at `bending` with `covariance` (rad²).
  double SigmaOf(const Rigid3& shaft, const Bending& bending,
                 const Eigen::Matrix2d& covariance) const;
  // The fusion of the first `count` inputs that fit (Fuse), with its position σ.
  bool FusedTip(Input* inputs, int count, const Rigid3& shaft, Bending* bending,
                Eigen::Matrix2d* covariance, double* sigma_mm) const;
  // Where the vision correction is to look (SampleResult::tipSearchToTracker), from the EM
  // estimates alone: their fusion (when there is one) and the searched pose's σ in mm and
  // degrees.
  struct Search {
    bool fused = false;
    Bending bending;
    double sigma_mm = 0.0;
    FitNoise noise;
  };
  Search SetSearch(Input* inputs, const Rigid3& shaft, SampleResult* sample) const;
  // The fused bending and its covariance over the used inputs; drops disagreeing ones.
  bool Fuse(Input* inputs, int count, Eigen::Vector2d* bending, Eigen::Matrix2d* covariance) const;
  // `fusedSigma_mm`: the fusion's σ, NaN without one (above the limit it left no fused tip).
  void SetState(const Input& raw, double fusedSigma_mm, SampleResult* sample) const;

  TipEstimatorSettings settings_;
  TipModelSearch search_;
  double fitLimit_ = 0.0;                     // χ², 4 degrees of freedom
  double rotationLimit_ = 0.0;                // χ², 3
  std::array<double, 3> consistencyLimit_{};  // χ², 2 (n − 1) for n estimates fused
  bool warm_ = false;
  double previousTime_s_ = 0.0;
  Bending previous_;
};

}  // namespace emtrust
