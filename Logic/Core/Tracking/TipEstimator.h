#pragma once

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipModelFit.h"

namespace emtrust {

// Which distrust sets a sample's state: the paper's δ of the shaft sensor, or the tip's own.
enum class DistrustSource { kShaft, kTip };
bool ParseDistrustSource(const char* text, DistrustSource* source);  // "Shaft" or "Tip"
const char* ToString(DistrustSource source);

struct TipEstimatorSettings {
  TipModelFitSettings fit;  // the model, its range, and the raw tip's noise against it
  // The redundancy-corrected tip carries the shaft sensor's noise as well as the tip's.
  double redundancyNoiseFactor = 1.5;
  double visionNoise_mm = 1.5;  // the vision correction's, per pose
  double visionNoise_deg = 1.5;
  DistrustSource source = DistrustSource::kTip;
  double threshold_mm = 5.0;  // on TipDistrust_mm, when it sets the state
  double maxWarmStartGap_s = 0.5;
};

// The per-sample use of the bending model, after the distrust monitor (Feuerstein et al.,
// IEEE TMI 2009, and beyond). Every estimate of the tip — the raw EM tip, the redundancy-
// corrected one and, where a frame gives it, the vision-corrected one — is brought to the
// bending nearest to it from the shaft's optical pose (TipModelFit); the fused bending is their
// mean weighted by each fit's information about the bending, discounted by how badly the
// estimate fits the model (1 / (1 + χ²/4): a pose no bending can reach says its source is in
// error). The fused tip is the shaft's optical pose through the model at that bending, so it
// is always a reachable pose and needs no past samples beyond the warm start. The tip's
// distrust is the distance of the raw tip from it: what the evidence says the raw tip is off.
// Allocates nothing.
class TipEstimator {
 public:
  explicit TipEstimator(const TipEstimatorSettings& settings);

  // Fills the bending fields of `sample` (a result of DistrustMonitor::Evaluate) and, with
  // DistrustSource::kTip, its state; a DISTORTED sample whose fused tip is known becomes
  // CORRECTED, the fused tip being what a host shows. `tipVisionToTracker` may be null.
  void Update(SampleResult* sample, const Rigid3* tipVisionToTracker = nullptr);

  const TipEstimatorSettings& settings() const { return settings_; }

 private:
  TipEstimatorSettings settings_;
  TipModelFitSettings redundancyFit_;  // the fit's settings with each estimate's noise
  TipModelFitSettings visionFit_;
  bool warm_ = false;
  double previousTime_s_ = 0.0;
  Bending previous_;
};

}  // namespace emtrust
