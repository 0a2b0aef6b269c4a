#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"
#include "Core/Tracking/PoseTrack.h"
#include "Core/Tracking/Roc.h"
#include "Pipeline/RecordingDetector.h"

namespace emtrust {

// One evaluated EM sample of a recording, judged against its ground truth.
struct EvaluatedSample {
  std::string distortion;          // the frame's `Distortion` field, "all" without one
  bool distorted = false;          // the state at the calibrated threshold was DISTORTED
  Distrust distrust;               // δ and its two parts
  double tipError_mm = 0.0;        // raw TipToTracker against the truth
  double tipRedundError_mm = 0.0;  // redundancy-corrected
  // With a bending calibration (TipEstimator): the sample's state, whether the raw tip fits the
  // model, the tip's distrust, the fused tip's error and 1-σ (NaN where no estimate fits the
  // model), and the error of the tip shown (the fused one where CORRECTED by it, else the raw).
  bool withModel = false;
  TrustState state = TrustState::kUnknown;
  bool tipFitsModel = false;
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();
  double tipModelError_mm = std::numeric_limits<double>::quiet_NaN();
  double tipFusedError_mm = std::numeric_limits<double>::quiet_NaN();
  double tipFusedSigma_mm = std::numeric_limits<double>::quiet_NaN();
  double tipShownError_mm = std::numeric_limits<double>::quiet_NaN();
  bool hasModel() const { return withModel; }
  bool hasFused() const { return std::isfinite(tipFusedError_mm); }
  // Flagged by the tip's distrust at `threshold_mm`: beyond it, or a raw tip the model cannot
  // reach whatever the threshold.
  bool TipFlagged(double threshold_mm) const {
    return !tipFitsModel || tipDistrust_mm > threshold_mm;
  }
};

// What a user is shown of the tip with a bending calibration (issue 21): the fused tip where a
// sample is CORRECTED, else the raw one, against the raw one; and how often a CORRECTED sample's
// fused tip is within three of its own σ of the truth.
struct ShownTipStatistics {
  long samples = 0;
  long corrected = 0;
  long worseBy3mm = 0;  // the tip shown is more than 3 mm further from the truth than raw
  long worseBy10mm = 0;
  double worstExcess_mm = 0.0;  // the most the tip shown is further than raw (≤ 0: never)
  long correctedWithin3Sigma = 0;
};
ShownTipStatistics ShownTipOf(const std::vector<EvaluatedSample>& samples);

// Frame-to-frame jitter of a tip estimate while the transducer is held (the true tip moved less
// than kHeldMotion_mm since the previous sample, 10 mm/s at 40 Hz): the RMS of the change of its
// error between samples, which is its change while the tip is still and leaves out the hand's
// own tremor while it is held.
inline constexpr double kHeldMotion_mm = 0.25;
struct JitterStatistics {
  ErrorStatistics raw, fused;
};

// Where a sample's true tip comes from.
enum class GroundTruth {
  kAuto,       // the tip body where the frame has it and the calibration knows TipToTipBody,
               // else the simulator's TipTrueToTracker
  kTipBody,    // TipBodyToTracker · TipToTipBody only (the paper's)
  kSimulator,  // TipTrueToTracker only
};
// "auto", "tipbody", "simulator"; false for anything else.
bool ParseGroundTruth(const std::string& text, GroundTruth* truth);

// The distrusts the project computes, each scored on its own: δ (eq. 2) and its translational
// and rotational parts, and the tip's own distrust with a bending calibration, so that a better
// distrust shows as a higher ROC curve.
enum class DistrustScore { kDistrust, kTranslation, kRotation, kTipDistrust };
inline constexpr std::array<DistrustScore, 3> kDistrustScores{
    DistrustScore::kDistrust, DistrustScore::kTranslation, DistrustScore::kRotation};
// "Distrust", "DistrustTranslation_mm", "DistrustRotation_deg", "TipDistrust_mm" (summary.json's
// keys).
const char* KeyOf(DistrustScore score);
// "δ = ‖t‖ + w·angle", "‖t_δ‖ (mm)", "angle(R_δ) (deg)" (the plots' titles).
const char* TitleOf(DistrustScore score);
double ScoreOf(const EvaluatedSample& sample, DistrustScore score);

// The samples of every recording given, pooled (`emtrust evaluate`): each frame that
// RecordingDetector evaluates — the code `emtrust detect` runs — with a tip and ground truth
// goes in; UNKNOWN samples are counted apart, as are samples without a tip or without truth.
class EvaluationPool {
 public:
  explicit EvaluationPool(GroundTruth truth = GroundTruth::kAuto,
                          std::optional<Rigid3> tipToTipBody = std::nullopt);

  void Add(const FrameDetection& detection);
  // The next samples are of `recording`: no jitter across the gap, and its tip body's poses for
  // the truth, looked up at each EM sample's time with the optical tracker's time offset and
  // pose gap, as the distrust monitor looks the shaft body up. (A frame's own optical poses are
  // the tracker's at the frame's timestamp, another instant than its EM sample's once the
  // devices' latencies differ; taken as they are, they put the truth of a moving tip off.)
  void StartRecording(const Sequence& recording, const DistrustSettings& distrust);
  // Pools the samples of `later`, recordings evaluated apart (`emtrust evaluate --jobs`), after
  // this pool's: the result is the pool that would have had the same recordings one after the
  // other, to the last bit (jitter is replayed in order, not summed in parts).
  void Append(EvaluationPool&& later);
  const std::vector<EvaluatedSample>& samples() const { return samples_; }
  std::size_t unknown() const { return unknown_; }
  std::size_t withoutTruth() const { return withoutTruth_; }
  std::size_t fromTipBody() const { return fromTipBody_; }
  std::size_t fromSimulator() const { return fromSimulator_; }
  std::size_t withModel() const { return withModel_; }
  JitterStatistics jitter() const;

 private:
  // The true tip of the frame, or false when it has none that `truth_` allows.
  bool TruthOf(const FrameDetection& detection, Eigen::Vector3d* tip_mm);

  GroundTruth truth_;
  std::optional<Rigid3> tipToTipBody_;
  std::optional<PoseTrack> tipBodies_;  // the current recording's
  double maxPoseGap_s_ = 0.1;
  std::vector<EvaluatedSample> samples_;
  std::size_t unknown_ = 0;
  std::size_t withoutTruth_ = 0;
  std::size_t fromTipBody_ = 0;
  std::size_t fromSimulator_ = 0;
  std::size_t withModel_ = 0;
  struct Previous {
    Eigen::Vector3d truth_mm, raw_mm, fused_mm;
    bool hasModel;
  };
  std::optional<Previous> previous_;
  // Each pair's change of the raw and the fused tip's error while held, in order.
  std::vector<double> jitterRaw_mm_, jitterFused_mm_;
};

// Table 1 for the tip's distrust at its own threshold: flagged when TipDistrust_mm exceeds it
// or the raw tip does not fit the model; the corrected error is the fused tip's where it has one.
DetectionTable TipDetectionAt(const std::vector<EvaluatedSample>& samples, double threshold_mm,
                              double errorLimit_mm);

// Table 1 at `threshold`: a sample is flagged when its distrust exceeds the threshold, as the
// distrust monitor flags it (DISTORTED), so that at the calibrated threshold this is the states'
// table. (The ROC's operating points flag distrust ≥ a threshold; the two differ only for a
// sample exactly at it.)
DetectionTable DetectionAt(const std::vector<EvaluatedSample>& samples, double threshold,
                           double errorLimit_mm);

// Table 2: the ROC of a distrust (δ unless told) for tip errors of at least each criterion.
std::vector<RocSummary> RocOf(const std::vector<EvaluatedSample>& samples,
                              const std::vector<double>& criteria_mm,
                              DistrustScore score = DistrustScore::kDistrust);

}  // namespace emtrust
