#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "IGTL/Messages.h"
#include "Report/TrustStatus.h"

namespace emtrust {

// What the bridge published for one EM sample, or for a laparoscope frame the vision-based
// correction corrected (state CORRECTED, at the frame's time).
struct ResultRow {
  TrustStatus status;
  std::optional<Eigen::Vector3d> tip_mm;  // TipToTracker: the tip as the EM tracker has it
  // The tip the overlay shows: TipToTracker when OK, when DISTORTED TipRedundToTracker (with a
  // bending calibration TipToTracker), TipVisionToTracker when CORRECTED by a frame,
  // TipFusedToTracker when an EM sample is CORRECTED by the bending model; none when UNKNOWN.
  std::optional<Eigen::Vector3d> shownTip_mm;
  // An EM sample's status (with TipDistrust_mm) CORRECTED by the fused tip, not a frame's.
  bool correctedByFusion = false;
  // Every estimate published for the sample (with a bending calibration, the model's too).
  std::optional<Eigen::Vector3d> redundTip_mm, modelTip_mm, fusedTip_mm;
};

// A received Overlay frame kept as the example of its outline's state.
struct OverlaySnapshot {
  TrustState state = TrustState::kUnknown;
  double time_s = 0.0;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // packed rows
};

// The results of `emtrust run` as a downstream client receives them (README "emtrust run"):
// TRANSFORMs, then the EMTrustStatus STRING that closes each update, and the Overlay IMAGE.
// Keeps one row per status and, for each state, the first Overlay drawn in that state's style
// after the state has held for `settle_s` (a CORRECTED overlay is the one the correction's own
// status announced), so that a snapshot shows the state and not a transition.
class ResultLog {
 public:
  explicit ResultLog(double settle_s = 0.2) : settle_s_(settle_s) {}

  // False, with `error` naming the message and field, for a message that is not what the bridge
  // sends (a status that is not its JSON, an Overlay that is not RGB); other names are ignored.
  bool Add(const Message& message, std::string* error);

  const std::vector<ResultRow>& rows() const { return rows_; }
  const std::optional<OverlaySnapshot>& snapshot(TrustState state) const {
    return snapshots_[int(state)];
  }
  std::uint64_t overlays() const { return overlays_; }

 private:
  struct Published {
    double time_s = -1.0;
    Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  };
  void OnStatus(const TrustStatus& status);
  bool OnOverlay(const ImageMessage& image, std::string* error);
  std::optional<Eigen::Vector3d> At(const Published& published, double time_s) const;

  double settle_s_;
  Published tip_, redundant_, vision_, model_, fused_;
  std::vector<ResultRow> rows_;
  std::optional<TrustState> sampleState_;  // of the latest EM sample; none before the first
  double sampleStateSince_s_ = 0.0;
  std::array<std::optional<OverlaySnapshot>, 4> snapshots_;
  std::uint64_t overlays_ = 0;
};

}  // namespace emtrust
