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
    case VisionCorrectionStatus::kFrameSize:
      return "frame size is not the calibrated camera's";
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

// The strip of undistorted pixels along the projected axis (a straight line: the pinhole
// projection of one) of the tip's straight part in view, reaching across it by the tip's radius
// and the margin at the nearest sampled depth. Along the axis it reaches past the last samples
// in view by the radius only: an EM error along the axis slides the edges along their own lines,
// which shortens the segments but does not move them. The strip is sheared so that the edges
// cross its rows at kEdgeSlope: edges that run along the pixel rows come out of Canny and
// HoughLinesP as long stairs whose end points tilt the segments by ~0.4° (measured on rendered
// frames), at ten degrees they do not. Its pixels may be coarser than the image's
// (maxRegionFocal_px). Empty when the axis is not in view.
PixelStrip VisionCorrector::RegionOfInterest(const CameraTipAxis& axis, double margin_mm) const {
  const CameraModel& camera = segmenter_.camera();
  const double radius_mm = 0.5 * options_.selection.tipDiameter_mm;
  const double focal_px = std::max(camera.fx_px(), camera.fy_px());
  constexpr int kSamples = 16;
  Eigen::Vector2d first, last;
  double nearest_mm = 1e300;
  int count = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const Eigen::Vector3d p =
        axis.base_mm + (options_.tipLength_mm * k / kSamples) * axis.direction;
    if (p.z() < options_.minDepth_mm) continue;
    const PixelPoint c = camera.UndistortedPixel({p.x() / p.z(), p.y() / p.z()});
    if (c.x_px < 0.0 || c.x_px >= camera.width_px() || c.y_px < 0.0 ||
        c.y_px >= camera.height_px()) {
      continue;
    }
    if (count++ == 0) first = Eigen::Vector2d(c.x_px, c.y_px);
    last = Eigen::Vector2d(c.x_px, c.y_px);
    nearest_mm = std::min(nearest_mm, p.z());
  }
  if (count == 0) return PixelStrip{};
  // An axis seen end-on projects to a point: any orientation will do.
  const Eigen::Vector2d along =
      (last - first).norm() > 1.0 ? (last - first).normalized() : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  const double reachAlong_px = focal_px * radius_mm / nearest_mm;
  const double reachAcross_px = focal_px * (radius_mm + margin_mm) / nearest_mm;
  constexpr double kEdgeSlope = 0.18;  // tan 10°
  const double pitch_px = std::max(1.0, focal_px / options_.maxRegionFocal_px);
  const double length_px = (last - first).norm() + 2.0 * reachAlong_px;
  const Eigen::Vector2d step = pitch_px * (along - kEdgeSlope * across);
  const Eigen::Vector2d origin = first - reachAlong_px * along - reachAcross_px * across;
  PixelStrip strip;
  strip.origin = PixelPoint{origin.x(), origin.y()};
  strip.stepX = step.x();
  strip.stepY = step.y();
  strip.acrossX = pitch_px * across.x();
  strip.acrossY = pitch_px * across.y();
  strip.length_px = int(std::ceil(length_px / pitch_px));
  strip.width_px = int(std::ceil((2.0 * reachAcross_px + kEdgeSlope * length_px) / pitch_px));
  return strip;
}

const VisionCorrectionResult& VisionCorrector::Correct(const Rgb8View& frame,
                                                       const Rigid3& cameraToTracker,
                                                       const Rigid3& tipToTracker,
                                                       double roiMargin_mm) {
  // Eq. 7: the EM tip pose in Camera coordinates; eq. 6: b and d there.
  const Rigid3 tipToCamera = cameraToTracker.inverse() * tipToTracker;
  result_ = VisionCorrectionResult{};
  result_.measuredAxis.base_mm = tipToCamera * tipAxisBase_mm_;
  result_.measuredAxis.direction = tipToCamera.linear() * tipAxisDirection_;
  result_.roi = RegionOfInterest(result_.measuredAxis, roiMargin_mm);
  selection_.Clear();
  segments_.clear();
  const CameraModel& camera = segmenter_.camera();
  if (frame.width != camera.width_px() || frame.height != camera.height_px()) {
    // A stream resized after calibration: the edges cannot be measured in calibrated pixels.
    result_.status = VisionCorrectionStatus::kFrameSize;
    return result_;
  }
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
