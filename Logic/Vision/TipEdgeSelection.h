#pragma once

#include <Eigen/Core>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// A line segment found in the undistorted image, end points in undistorted pixels (the image
// cv::undistort gives with the camera's own matrix).
struct ImageSegment {
  PixelPoint first;
  PixelPoint second;
};

// The tip axis measured by EM, in Camera coordinates (eq. 6): b_C and the unit d_C.
struct CameraTipAxis {
  Eigen::Vector3d base_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// One segment's plane through the camera centre compared with the measured axis.
struct EdgePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, n · (d_C × b_C) ≥ 0
  double angle_rad = 0.0;                             // α of eq. 8
  double distance_mm = 0.0;                           // d of eq. 9
  int segment = 0;                                    // index into the segments
};

// The thresholds of "Vision-Based Correction", defaults as the paper chose them.
struct EdgeSelectionOptions {
  double maxAngle_deg = 5.0;          // α_thresh
  double maxDistance_mm = 30.0;       // d_thresh
  double tipDiameter_mm = 10.0;       // LAP8-4
  double diameterTolerance_mm = 2.0;  // |d_pos,max − d_neg,max| = 10 ± 2 mm
  double edgeBand_mm = 2.0;           // kept: within this of the outermost plane
};

enum class EdgeSelectionStatus {
  kSelected,
  kNoSegments,       // no segment at all in the region
  kNoCandidates,     // none passes |α| < α_thresh and |d| < d_thresh
  kWidthOutOfRange,  // outermost planes not a tip diameter apart (one edge hidden, say)
};

const char* Describe(EdgeSelectionStatus status);

// What the selection found; the planes vector holds the candidates, `edges` the indices into
// it of the planes kept for the mean.
struct EdgeSelection {
  EdgeSelectionStatus status = EdgeSelectionStatus::kNoSegments;
  std::vector<EdgePlane> candidates;
  std::vector<int> edges;
  double maxPositive_mm = 0.0;  // d_pos,max: the largest d of the candidates
  double maxNegative_mm = 0.0;  // d_neg,max: the smallest
  double width_mm = 0.0;        // d_pos,max − d_neg,max
  Eigen::Vector3d meanNormal = Eigen::Vector3d::Zero();  // n̄
  double meanAngle_rad = 0.0;                            // ᾱ
  double offset_mm = 0.0;                                // d_est
  int segmentsSeen = 0;

  // Empties the vectors but keeps their capacity (per-frame reuse).
  void Clear();
};

// The plane through the camera centre and a segment (eq. 5: X = K⁻¹ x, n ∝ X₁ × X₂), its normal
// turned to the side of d_C × b_C, and its angle (eq. 8) and distance (eq. 9) to the axis.
EdgePlane PlaneOf(const ImageSegment& segment, const CameraModel& camera,
                  const CameraTipAxis& axis);

// The paper's selection over all segments: candidates by α and d, the outermost distances on
// both sides, the width check, the planes within the edge band of the outermost, and their mean
// normal, mean angle and d_est = ½(d_pos,max + d_neg,max). Fills `selection` (reused).
// The outermost planes are the largest and the smallest d: the paper's positive and negative
// maxima while b lies between the edges, and still the two edges when an EM error of more than
// the tip's radius has put b outside them (both d of one sign), which the paper's d_thresh of
// 30 mm is meant to allow.
void SelectTipEdges(const std::vector<ImageSegment>& segments, const CameraModel& camera,
                    const CameraTipAxis& axis, const EdgeSelectionOptions& options,
                    EdgeSelection* selection);

// The correction in Camera coordinates (figure 4) for a selection with status kSelected: the
// axis moves by −d_est · n̄, which puts the base point on the mean plane (d > 0 means above it,
// eq. 9), then turns by ᾱ about r = n̄ × d_C through the moved base point (Rodrigues), which
// brings d_C into the plane. Applied to the EM tip pose in Camera coordinates it gives the
// vision-corrected one.
Rigid3 CorrectionInCamera(const EdgeSelection& selection, const CameraTipAxis& axis);

}  // namespace emtrust
