#pragma once

#include <Eigen/Core>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Vision/TipEdgeSelection.h"
#include "Vision/TipSegmenter.h"

namespace emtrust {

struct VisionCorrectionOptions {
  EdgeSelectionOptions selection;
  SegmentationOptions segmentation;
  // The straight part of the tip ahead of the base point b, whose edges are looked for.
  double tipLength_mm = 50.0;
  // The region of interest holds the tip as predicted by EM widened by this much on both sides
  // (beyond its radius): the lateral EM error the search allows for. The paper's errors in a
  // distorted field average 10 mm; d_thresh (30 mm) is the most that could ever be accepted.
  double roiMargin_mm = 10.0;
  // The region is resampled at a pixel pitch that keeps its focal length at most this: the PAL
  // camera's 515 px already gives a few hundredths of a degree, and an HD frame's ~1400 px
  // would only multiply the pixels Canny and Hough go through (by ~5).
  double maxRegionFocal_px = 600.0;
  double minDepth_mm = 5.0;  // axis points nearer the lens than this are not projected
};

enum class VisionCorrectionStatus {
  kCorrected,
  kTipOutOfView,  // the predicted tip does not project into the image
  kNoSegments,
  kNoCandidates,
  kWidthOutOfRange,
  kFrameSize,  // the frame is not of the calibrated camera's size
};

const char* Describe(VisionCorrectionStatus status);

struct VisionCorrectionResult {
  VisionCorrectionStatus status = VisionCorrectionStatus::kTipOutOfView;
  Rigid3 tipVisionToTracker = Rigid3::Identity();  // valid when corrected()
  Rigid3 correctionInCamera = Rigid3::Identity();  // maps the EM pose to the corrected one
  CameraTipAxis measuredAxis;                      // b_C, d_C (eq. 6–7)
  PixelStrip roi;                                  // undistorted pixels
  bool corrected() const { return status == VisionCorrectionStatus::kCorrected; }
};

// The vision-based correction of the tip sensor for one laparoscope frame ("Vision-Based
// Correction", eq. 5–9, figure 4): the EM-measured tip axis is brought into Camera coordinates,
// a region of interest is cut around its projection, the tip's edges are segmented there
// (TipSegmenter) and selected (SelectTipEdges), and the correction that aligns the measured axis
// with the segmented one is applied to the EM tip pose, giving TipVisionToTracker. One corrector
// per camera; it keeps every buffer between frames.
class VisionCorrector {
 public:
  // b and d in Tip coordinates (the tip axis calibration).
  VisionCorrector(const CameraModel& camera, const Eigen::Vector3d& tipAxisBase_mm,
                  const Eigen::Vector3d& tipAxisDirection,
                  const VisionCorrectionOptions& options = {});

  // `cameraToTracker` = LapBodyToTracker · CameraToLapBody (telescope angle included);
  // `tipToTracker` is the raw EM chain EmBodyToTracker · EmTrackerToEmBody · TipToEmTracker.
  const VisionCorrectionResult& Correct(const Rgb8View& frame, const Rigid3& cameraToTracker,
                                        const Rigid3& tipToTracker) {
    return Correct(frame, cameraToTracker, tipToTracker, options_.roiMargin_mm);
  }
  // The same around a predicted tip known better than the raw EM one (the fused tip of a
  // bending calibration): a region of interest `roiMargin_mm` beyond the tip's radius, so that
  // the edges of metal near the tip stay out of it.
  const VisionCorrectionResult& Correct(const Rgb8View& frame, const Rigid3& cameraToTracker,
                                        const Rigid3& tipToTracker, double roiMargin_mm);

  // The segments and the selection of the last frame (for figures and tests).
  const std::vector<ImageSegment>& segments() const { return segments_; }
  const EdgeSelection& selection() const { return selection_; }
  const VisionCorrectionOptions& options() const { return options_; }

 private:
  PixelStrip RegionOfInterest(const CameraTipAxis& axis, double margin_mm) const;

  TipSegmenter segmenter_;
  Eigen::Vector3d tipAxisBase_mm_;
  Eigen::Vector3d tipAxisDirection_;
  VisionCorrectionOptions options_;
  std::vector<ImageSegment> segments_;
  EdgeSelection selection_;
  VisionCorrectionResult result_;
};

}  // namespace emtrust
