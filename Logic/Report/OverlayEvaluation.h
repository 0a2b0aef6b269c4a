#pragma once

#include <array>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Report/OverlayErrors.h"
#include "Vision/ImageBuffer.h"
#include "Vision/MarkerSegmenter.h"

namespace emtrust {

// One laparoscope frame of an evaluation: the camera, the tip body and every estimate of the tip
// at the frame's time, all in Tracker coordinates.
struct OverlayFrameInput {
  const Rgb8View* image = nullptr;  // the frame the marker is segmented in; null: projected only
  Rigid3 cameraToTracker = Rigid3::Identity();
  Rigid3 tipBodyToTracker = Rigid3::Identity();  // optical: the reference marker at its origin
  bool distorted = false;                        // the frame's Distortion field is not "none"
  Rigid3 tipToTracker = Rigid3::Identity();      // raw EM
  Rigid3 tipRedundToTracker = Rigid3::Identity();
  const Rigid3* tipVisionToTracker = nullptr;  // null where the vision correction gave none
  // With a bending calibration (TipEstimator); null without one.
  const Rigid3* tipModelToTracker = nullptr;
  const Rigid3* tipFusedToTracker = nullptr;
};

// The paper's Table 3 over an evaluation's frames ("Overlay" of Feuerstein 2008): in each frame
// the reference marker is segmented where it is visible (else its optical position projected),
// and the marker as optical tracking alone, raw EM, the redundancy-based and the vision-based
// correction place it — each estimate of the tip carried to the marker by TipToTipBody⁻¹ — is
// compared with it in millimetres in the image plane (eq. 10–11), undistorted and distorted
// frames apart. The vision row counts the frames the correction was applied to; the model-based
// and fused rows (issue 14) the frames with a bending calibration.
class OverlayEvaluation {
 public:
  static constexpr double kMarkerDiameter_mm = 11.5;  // the simulator's (NDI passive spheres)

  OverlayEvaluation(const CameraModel& camera, const Rigid3& tipToTipBody,
                    double markerDiameter_mm = kMarkerDiameter_mm);

  void Add(const OverlayFrameInput& input);
  // Adds the frames of `later`, an evaluation of other frames made apart (`emtrust evaluate
  // --jobs`) with the same camera, after this one's: the table is that of one evaluation of all
  // frames in this order, to the last bit (the accepted frames' errors are replayed).
  void Append(const OverlayEvaluation& later);

  const OverlayErrorTable& table() const { return table_; }
  long segmented() const { return segmented_; }
  long projected() const { return projected_; }
  long rejected() const { return rejected_; }  // outside 5–20 cm, out of view, behind
  // Of the accepted frames with an image, how many the segmenter left at each MarkerStatus.
  long withMarkerStatus(MarkerStatus status) const { return markerStatus_[int(status)]; }

 private:
  CameraModel camera_;
  Eigen::Vector3d markerInTip_mm_;  // TipToTipBody⁻¹ applied to the tip body's origin
  double markerDiameter_mm_;
  MarkerSegmenter segmenter_;
  OverlayErrorTable table_;
  OverlayFrame frame_;
  OverlayFrameErrors errors_;
  long segmented_ = 0;
  long projected_ = 0;
  long rejected_ = 0;
  std::array<long, 4> markerStatus_{};
  // The accepted frames, in order, for Append: their group and each estimator's error.
  struct Accepted {
    int group = 0;
    std::array<double, 6> error_mm{};
  };
  std::vector<Accepted> accepted_;
};

}  // namespace emtrust
