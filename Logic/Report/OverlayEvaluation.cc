#include "Report/OverlayEvaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace emtrust {
namespace {

enum Estimator { kOptical, kRawEm, kRedundancy, kVision, kModel, kFused, kEstimators };

}  // namespace

OverlayEvaluation::OverlayEvaluation(const CameraModel& camera, const Rigid3& tipToTipBody,
                                     double markerDiameter_mm)
    : camera_(camera),
      markerInTip_mm_(tipToTipBody.inverse().translation()),
      markerDiameter_mm_(markerDiameter_mm),
      segmenter_(camera),
      table_({"Undistorted", "Distorted"}, {"ProjectedOT", "ProjectedEMT", "RedundancyCorrection",
                                            "VisionCorrection", "ModelBased", "Fused"}) {
  frame_.estimatesInTracker_mm.resize(kEstimators);
}

void OverlayEvaluation::Add(const OverlayFrameInput& input) {
  frame_.cameraToTracker = input.cameraToTracker;
  frame_.markerInTracker_mm = input.tipBodyToTracker.translation();
  frame_.segmentedMarker.reset();
  std::optional<MarkerStatus> markerStatus;
  const Eigen::Vector3d markerInCamera_mm =
      input.cameraToTracker.inverse() * frame_.markerInTracker_mm;
  if (input.image != nullptr && markerInCamera_mm.z() > 0.0) {
    const NormalisedPoint ray{markerInCamera_mm.x() / markerInCamera_mm.z(),
                              markerInCamera_mm.y() / markerInCamera_mm.z()};
    const MarkerDetection& found =
        segmenter_.Find(*input.image, camera_.UndistortedPixel(ray),
                        MarkerRadius_px(camera_, markerInCamera_mm, markerDiameter_mm_));
    if (found.status == MarkerStatus::kFound) frame_.segmentedMarker = found.centre;
    markerStatus = found.status;
  }
  std::vector<Eigen::Vector3d>& estimates = frame_.estimatesInTracker_mm;
  estimates[kOptical] = frame_.markerInTracker_mm;
  estimates[kRawEm] = input.tipToTracker * markerInTip_mm_;
  estimates[kRedundancy] = input.tipRedundToTracker * markerInTip_mm_;
  // An estimate the frame lacks stands in as the raw one, and its error is dropped below.
  auto orRaw = [&](const Rigid3* tip) { return tip ? *tip * markerInTip_mm_ : estimates[kRawEm]; };
  estimates[kVision] = orRaw(input.tipVisionToTracker);
  estimates[kModel] = orRaw(input.tipModelToTracker);
  estimates[kFused] = orRaw(input.tipFusedToTracker);
  ComputeOverlayErrors(camera_, frame_, {}, &errors_);
  if (errors_.status != OverlayFrameStatus::kAccepted) {
    ++rejected_;
    return;
  }
  ++(frame_.segmentedMarker ? segmented_ : projected_);
  if (markerStatus) ++markerStatus_[int(*markerStatus)];
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  if (input.tipVisionToTracker == nullptr) errors_.error_mm[kVision] = kNone;
  if (input.tipModelToTracker == nullptr) errors_.error_mm[kModel] = kNone;
  if (input.tipFusedToTracker == nullptr) errors_.error_mm[kFused] = kNone;
  table_.Add(input.distorted ? 1 : 0, errors_);
  Accepted& accepted = accepted_.emplace_back();
  accepted.group = input.distorted ? 1 : 0;
  std::copy(errors_.error_mm.begin(), errors_.error_mm.end(), accepted.error_mm.begin());
}

void OverlayEvaluation::Append(const OverlayEvaluation& later) {
  for (const Accepted& frame : later.accepted_) {
    for (int estimator = 0; estimator < kEstimators; ++estimator) {
      table_.Add(frame.group, estimator, frame.error_mm[estimator]);
    }
    accepted_.push_back(frame);
  }
  segmented_ += later.segmented_;
  projected_ += later.projected_;
  rejected_ += later.rejected_;
  for (std::size_t i = 0; i < markerStatus_.size(); ++i) markerStatus_[i] += later.markerStatus_[i];
}

}  // namespace emtrust
