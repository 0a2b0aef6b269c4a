#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"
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
  // With a bending calibration (TipEstimator); NaN without one.
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();
  double tipModelError_mm = std::numeric_limits<double>::quiet_NaN();
  double tipFusedError_mm = std::numeric_limits<double>::quiet_NaN();
  bool hasModel() const { return std::isfinite(tipDistrust_mm); }
};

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
  // The next samples are of another recording: no jitter across the gap.
  void StartRecording() { previous_.reset(); }
  const std::vector<EvaluatedSample>& samples() const { return samples_; }
  std::size_t unknown() const { return unknown_; }
  std::size_t withoutTruth() const { return withoutTruth_; }
  std::size_t fromTipBody() const { return fromTipBody_; }
  std::size_t fromSimulator() const { return fromSimulator_; }
  std::size_t withModel() const { return withModel_; }
  const JitterStatistics& jitter() const { return jitter_; }

 private:
  // The true tip of the frame, or false when it has none that `truth_` allows.
  bool TruthOf(const FrameDetection& detection, Eigen::Vector3d* tip_mm);

  GroundTruth truth_;
  std::optional<Rigid3> tipToTipBody_;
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
  JitterStatistics jitter_;
};

// Table 1 for the tip's distrust at its own threshold: flagged when TipDistrust_mm exceeds it.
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
