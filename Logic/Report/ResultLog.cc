#include "Report/ResultLog.h"

#include <cmath>

#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"

namespace emtrust {
namespace {

// The bridge stamps an update's transforms and status with one time: the OpenIGTLink header's
// 32.32 fixed point keeps it to a fraction of a nanosecond, the status's JSON to a microsecond.
// Samples and frames are milliseconds apart.
constexpr double kSameTime_s = 1e-4;

}  // namespace

bool ResultLog::Add(const Message& message, std::string* error) {
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    Published* published = transform->deviceName == outputs::kTipToTracker         ? &tip_
                           : transform->deviceName == outputs::kTipRedundToTracker ? &redundant_
                           : transform->deviceName == outputs::kTipVisionToTracker ? &vision_
                           : transform->deviceName == outputs::kTipModelToTracker  ? &model_
                           : transform->deviceName == outputs::kTipFusedToTracker  ? &fused_
                                                                                   : nullptr;
    if (published != nullptr) {
      published->time_s = transform->timestamp_s;
      published->position_mm = transform->transform.translation();
    }
    return true;
  }
  if (const auto* text = std::get_if<StringMessage>(&message)) {
    if (text->deviceName != kStatusDeviceName) return true;
    const std::optional<TrustStatus> status = ParseTrustStatus(text->text, error);
    if (status) OnStatus(*status);
    return status.has_value();
  }
  if (const auto* image = std::get_if<ImageMessage>(&message)) {
    return image->deviceName != outputs::kOverlay || OnOverlay(*image, error);
  }
  return true;
}

std::optional<Eigen::Vector3d> ResultLog::At(const Published& published, double time_s) const {
  if (std::abs(published.time_s - time_s) > kSameTime_s) return std::nullopt;
  return published.position_mm;
}

void ResultLog::OnStatus(const TrustStatus& status) {
  ResultRow row;
  row.status = status;
  const double t = status.time_s;
  row.tip_mm = At(tip_, t);
  row.redundTip_mm = At(redundant_, t);
  row.modelTip_mm = At(model_, t);
  row.fusedTip_mm = At(fused_, t);
  // A frame's CORRECTED status carries no distrust; an EM sample's always has the tip's.
  row.correctedByFusion =
      status.state == TrustState::kCorrected && std::isfinite(status.tipDistrust_mm);
  switch (status.state) {
    case TrustState::kOk:
      row.shownTip_mm = row.tip_mm;
      break;
    case TrustState::kDistorted:
      // With a bending calibration (TipModelToTracker in the update) the raw tip, else the
      // redundancy-corrected one (OnlinePipeline's Shown).
      row.shownTip_mm = row.modelTip_mm ? row.tip_mm : At(redundant_, t);
      break;
    case TrustState::kCorrected:
      row.shownTip_mm = row.correctedByFusion ? row.fusedTip_mm : At(vision_, t);
      break;
    case TrustState::kUnknown:
      break;
  }
  const bool sample = status.state != TrustState::kCorrected || row.correctedByFusion;
  if (sample && sampleState_ != status.state) {
    sampleState_ = status.state;
    sampleStateSince_s_ = t;
  }
  rows_.push_back(std::move(row));
}

bool ResultLog::OnOverlay(const ImageMessage& image, std::string* error) {
  const std::size_t bytes = std::size_t(image.width) * std::size_t(image.height) * 3;
  if (image.format != PixelFormat::kRgb8 || image.pixels.size() != bytes) {
    *error = "IMAGE Overlay: expected RGB pixels, width × height × 3 bytes";
    return false;
  }
  ++overlays_;
  const bool corrected = !rows_.empty() && rows_.back().status.state == TrustState::kCorrected &&
                         !rows_.back().correctedByFusion &&
                         std::abs(rows_.back().status.time_s - image.timestamp_s) <= kSameTime_s;
  if (!corrected && !sampleState_) return true;  // no status yet: its state is not known
  const TrustState state = corrected ? TrustState::kCorrected : *sampleState_;
  std::optional<OverlaySnapshot>& snapshot = snapshots_[int(state)];
  if (snapshot || (!corrected && image.timestamp_s - sampleStateSince_s_ < settle_s_)) return true;
  snapshot = OverlaySnapshot{state, image.timestamp_s, image.width, image.height, image.pixels};
  return true;
}

}  // namespace emtrust
