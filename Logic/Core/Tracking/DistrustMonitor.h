#pragma once

#include "Core/Tracking/Distrust.h"
#include "Core/Tracking/PoseTrack.h"
#include "Core/Tracking/RedundancyCorrection.h"
#include "Core/Tracking/TrustState.h"

namespace emtrust {

// What the monitor needs from a calibration file.
struct DistrustSettings {
  Rigid3 shaftToShaftBody = Rigid3::Identity();   // hand-eye X
  Rigid3 emTrackerToEmBody = Rigid3::Identity();  // hand-eye Y
  double threshold = 0.0;                         // δ_thresh, in δ's units (mm + weight · deg)
  double rotationWeight_mmPerDeg = kDefaultRotationWeight_mmPerDeg;
  double maxPoseGap_s = 0.1;  // how far from the EM sample an optical pose may be
  RedundancyMethod redundancyMethod = RedundancyMethod::kPaper;
  double opticalTimeOffset_s = 0.0;  // PLUS LocalTimeOffsetSec of the optical tracker
};

// The result for one EM sample. A fixed-size value: filling it allocates nothing.
struct SampleResult {
  double time_s = 0.0;
  TrustState state = TrustState::kUnknown;
  char reason[160] = "";                       // why UNKNOWN, or why not CORRECTED (or empty)
  Distrust distrust;                           // valid unless UNKNOWN
  Rigid3 shaftToTracker = Rigid3::Identity();  // EM chain
  Rigid3 shaftCalibratedToTracker = Rigid3::Identity();  // optical chain (ShaftBody · X)
  // The tip sensor's sample was valid and the transmitter body known; also when UNKNOWN for
  // want of the shaft body, with the redundancy-corrected tip then equal to the raw one.
  bool hasTip = false;
  Rigid3 tipToTracker = Rigid3::Identity();        // EM chain, raw
  Rigid3 tipRedundToTracker = Rigid3::Identity();  // redundancy-corrected
  // With a bending model (TipEstimator), when the tip and the shaft's optical pose are known:
  // the reachable tip nearest to the raw one and what it leaves unexplained.
  bool hasModel = false;
  Rigid3 tipModelToTracker = Rigid3::Identity();
  double modelResidual_mm = 0.0;
  double modelResidual_deg = 0.0;
  bool tipFitsModel = false;  // the stated noise explains that residual (else DISTORTED)
  // Where some estimate of the tip fits the model and the fusion is certain enough
  // (TipEstimatorSettings::maxFusedSigma_mm): the fused tip and its 1-σ position uncertainty
  // (NaN otherwise). The tip's own distrust: the raw tip's distance from the fused
  // tip, or where there is none from its own nearest reachable pose.
  bool hasFused = false;
  Rigid3 tipFusedToTracker = Rigid3::Identity();
  double tipFusedSigma_mm = 0.0;
  double tipDistrust_mm = 0.0;
  // Where the vision-based correction looks for the tip (TipSearch): the fused tip, or where
  // there is none every estimate weighted down by its misfit, none left out — a guess with its
  // σ, never shown.
  Rigid3 tipSearchToTracker = Rigid3::Identity();
  double tipSearchSigma_mm = 0.0;
};

// Online error detection (Feuerstein et al. 2008, "Online Error Detection"): keeps the recent
// optical poses of the shaft body and the transmitter body, and for every EM sample of the shaft
// sensor looks them up at the sample's time, computes δ (eq. 1–2), compares it with the
// threshold, and corrects the tip sensor by redundancy (eq. 3–4).
class DistrustMonitor {
 public:
  explicit DistrustMonitor(const DistrustSettings& settings, std::size_t historyLength = 512);

  // Optical samples, in time order (device time; the optical offset is applied here).
  bool AddShaftBodyToTracker(double time_s, const Rigid3& pose, TransformStatus status);
  bool AddEmBodyToTracker(double time_s, const Rigid3& pose, TransformStatus status);

  // One EM sample (time already on the common base). `tipToEmTracker` may be null.
  void Evaluate(double time_s, const Rigid3& shaftToEmTracker, TransformStatus shaftStatus,
                const Rigid3* tipToEmTracker, TransformStatus tipStatus,
                SampleResult* result) const;

  const DistrustSettings& settings() const { return settings_; }
  // New settings from the next sample on, keeping the optical histories: the caller keeps the
  // optical time offset (the histories were shifted by it).
  void Retune(const DistrustSettings& settings) { settings_ = settings; }

 private:
  // The pose at `time_s`; false, with why in `reason` (SampleResult::reason; may be null) when
  // there is none.
  bool LookUp(const PoseTrack& track, const char* name, double time_s, Rigid3* pose,
              char* reason) const;

  DistrustSettings settings_;
  PoseTrack shaftBodyToTracker_;
  PoseTrack emBodyToTracker_;
};

}  // namespace emtrust
