#include "Vision/VisionCorrection.h"

#include <algorithm>
#include <cmath>

namespace emtrust {
namespace {

VisionCorrectionStatus StatusOf(EdgeSelectionStatus status) {
  switch (status) {
    case EdgeSelectionStatus::kSelected:
      return VisionCorrectionStatus::kCorrected;
    case EdgeSelectionStatus::kNoSegments:
      return VisionCorrectionStatus::kNoSegments;
    case EdgeSelectionStatus::kNoCandidates:
      return VisionCorrectionStatus::kNoCandidates;
    case EdgeSelectionStatus::kWidthOutOfRange:
      return VisionCorrectionStatus::kWidthOutOfRange;
  }
  return VisionCorrectionStatus::kNoSegments;
}

}  // namespace

const char* Describe(VisionCorrectionStatus status) {
  switch (status) {
    case VisionCorrectionStatus::kCorrected:
      return "corrected";
    case VisionCorrectionStatus::kTipOutOfView:
      return "tip out of view";
    case VisionCorrectionStatus::kNoSegments:
      return Describe(EdgeSelectionStatus::kNoSegments);
    case VisionCorrectionStatus::kNoCandidates:
      return Describe(EdgeSelectionStatus::kNoCandidates);
    case VisionCorrectionStatus::kWidthOutOfRange:
      return Describe(EdgeSelectionStatus::kWidthOutOfRange);
  }
  return "unknown";
}

VisionCorrector::VisionCorrector(const CameraModel& camera, const Eigen::Vector3d& tipAxisBase_mm,
                                 const Eigen::Vector3d& tipAxisDirection,
                                 const VisionCorrectionOptions& options)
    : segmenter_(camera),
      tipAxisBase_mm_(tipAxisBase_mm),
      tipAxisDirection_(tipAxisDirection.normalized()),
      options_(options) {}

// The bounding box, in undistorted pixels, of the tip's straight part widened by its radius
// and the margin, sampled along the axis (the widening is in millimetres at each point's depth).
// Empty when no sampled point lies in front of the camera or the box misses the image.
PixelRect VisionCorrector::RegionOfInterest(const CameraTipAxis& axis) const {
  const CameraModel& camera = segmenter_.camera();
  const double reach_mm = 0.5 * options_.selection.tipDiameter_mm + options_.roiMargin_mm;
  constexpr int kSamples = 16;
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  bool axisInImage = false;
  for (int k = 0; k <= kSamples; ++k) {
    const Eigen::Vector3d p =
        axis.base_mm + (options_.tipLength_mm * k / kSamples) * axis.direction;
    if (p.z() < options_.minDepth_mm) continue;
    const PixelPoint centre = camera.UndistortedPixel({p.x() / p.z(), p.y() / p.z()});
    const double reachU_px = camera.fx_px() * reach_mm / p.z();
    const double reachV_px = camera.fy_px() * reach_mm / p.z();
    u0 = std::min(u0, centre.x_px - reachU_px);
    u1 = std::max(u1, centre.x_px + reachU_px);
    v0 = std::min(v0, centre.y_px - reachV_px);
    v1 = std::max(v1, centre.y_px + reachV_px);
    axisInImage = axisInImage || (centre.x_px >= 0.0 && centre.x_px < camera.width_px() &&
                                  centre.y_px >= 0.0 && centre.y_px < camera.height_px());
  }
  if (!axisInImage) return PixelRect{};
  const int x0 = std::max(0, int(std::floor(u0)));
  const int y0 = std::max(0, int(std::floor(v0)));
  const int x1 = std::min(camera.width_px(), int(std::ceil(u1)) + 1);
  const int y1 = std::min(camera.height_px(), int(std::ceil(v1)) + 1);
  return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

const VisionCorrectionResult& VisionCorrector::Correct(const Rgb8Image& frame,
                                                       const Rigid3& cameraToTracker,
                                                       const Rigid3& tipToTracker) {
  // Eq. 7: the EM tip pose in Camera coordinates; eq. 6: b and d there.
  const Rigid3 tipToCamera = cameraToTracker.inverse() * tipToTracker;
  result_ = VisionCorrectionResult{};
  result_.measuredAxis.base_mm = tipToCamera * tipAxisBase_mm_;
  result_.measuredAxis.direction = tipToCamera.linear() * tipAxisDirection_;
  result_.roi = RegionOfInterest(result_.measuredAxis);
  selection_.Clear();
  segments_.clear();
  if (result_.roi.empty()) {
    result_.status = VisionCorrectionStatus::kTipOutOfView;
    return result_;
  }
  segmenter_.Segment(frame, result_.roi, options_.segmentation, &segments_);
  SelectTipEdges(segments_, segmenter_.camera(), result_.measuredAxis, options_.selection,
                 &selection_);
  result_.status = StatusOf(selection_.status);
  if (!result_.corrected()) return result_;
  result_.correctionInCamera = CorrectionInCamera(selection_, result_.measuredAxis);
  result_.tipVisionToTracker = cameraToTracker * result_.correctionInCamera * tipToCamera;
  return result_;
}

}  // namespace emtrust
