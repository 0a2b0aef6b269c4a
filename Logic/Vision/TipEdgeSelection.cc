#include "Vision/TipEdgeSelection.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

const char* Describe(EdgeSelectionStatus status) {
  switch (status) {
    case EdgeSelectionStatus::kSelected:
      return "tip edges found";
    case EdgeSelectionStatus::kNoSegments:
      return "no line segments near the predicted tip";
    case EdgeSelectionStatus::kNoCandidates:
      return "no segment parallel to and near the measured tip axis";
    case EdgeSelectionStatus::kWidthOutOfRange:
      return "outermost edge candidates are not a tip diameter apart";
  }
  return "unknown";
}

void EdgeSelection::Clear() {
  status = EdgeSelectionStatus::kNoSegments;
  candidates.clear();
  edges.clear();
  maxPositive_mm = maxNegative_mm = width_mm = offset_mm = meanAngle_rad = 0.0;
  meanNormal.setZero();
  segmentsSeen = 0;
}

EdgePlane PlaneOf(const ImageSegment& segment, const CameraModel& camera,
                  const CameraTipAxis& axis) {
  // Eq. 5: each end point on the image plane Z_C = 1.
  auto backProjected = [&](const PixelPoint& p) {
    return Eigen::Vector3d((p.x_px - camera.cx_px()) / camera.fx_px(),
                           (p.y_px - camera.cy_px()) / camera.fy_px(), 1.0);
  };
  EdgePlane plane;
  plane.normal = backProjected(segment.first).cross(backProjected(segment.second)).normalized();
  // One orientation for all planes, so that the sign of d tells the side of the axis.
  if (plane.normal.dot(axis.direction.cross(axis.base_mm)) < 0.0) plane.normal = -plane.normal;
  plane.angle_rad = std::asin(std::clamp(plane.normal.dot(axis.direction), -1.0, 1.0));  // eq. 8
  plane.distance_mm = plane.normal.dot(axis.base_mm);                                    // eq. 9
  return plane;
}

void SelectTipEdges(const std::vector<ImageSegment>& segments, const CameraModel& camera,
                    const CameraTipAxis& axis, const EdgeSelectionOptions& options,
                    EdgeSelection* selection) {
  selection->Clear();
  selection->segmentsSeen = int(segments.size());
  if (segments.empty()) return;
  const double maxAngle_rad = RadFromDeg(options.maxAngle_deg);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EdgePlane plane = PlaneOf(segments[i], camera, axis);
    plane.segment = int(i);
    if (std::abs(plane.angle_rad) < maxAngle_rad &&
        std::abs(plane.distance_mm) < options.maxDistance_mm) {
      selection->candidates.push_back(plane);
    }
  }
  if (selection->candidates.empty()) {
    selection->status = EdgeSelectionStatus::kNoCandidates;
    return;
  }
  double positive = -1e300, negative = 1e300;
  for (const EdgePlane& plane : selection->candidates) {
    positive = std::max(positive, plane.distance_mm);
    negative = std::min(negative, plane.distance_mm);
  }
  selection->maxPositive_mm = positive;
  selection->maxNegative_mm = negative;
  selection->width_mm = positive - negative;
  if (std::abs(selection->width_mm - options.tipDiameter_mm) > options.diameterTolerance_mm) {
    selection->status = EdgeSelectionStatus::kWidthOutOfRange;
    return;
  }
  // Lines across the tip (reflections, the highlight stripe) are left out: only those near
  // either outermost plane describe an edge.
  Eigen::Vector3d normalSum = Eigen::Vector3d::Zero();
  double angleSum = 0.0;
  for (std::size_t k = 0; k < selection->candidates.size(); ++k) {
    const EdgePlane& plane = selection->candidates[k];
    if (positive - plane.distance_mm < options.edgeBand_mm ||
        plane.distance_mm - negative < options.edgeBand_mm) {
      selection->edges.push_back(int(k));
      normalSum += plane.normal;
      angleSum += plane.angle_rad;
    }
  }
  selection->meanNormal = normalSum.normalized();
  selection->meanAngle_rad = angleSum / double(selection->edges.size());
  selection->offset_mm = 0.5 * (positive + negative);
  selection->status = EdgeSelectionStatus::kSelected;
}

Rigid3 CorrectionInCamera(const EdgeSelection& selection, const CameraTipAxis& axis) {
  const Eigen::Vector3d translation = -selection.offset_mm * selection.meanNormal;
  const Eigen::Vector3d movedBase = axis.base_mm + translation;
  const Eigen::Vector3d r = selection.meanNormal.cross(axis.direction).normalized();
  Rigid3 correction = Rigid3::Identity();
  correction.linear() = Eigen::AngleAxisd(selection.meanAngle_rad, r).toRotationMatrix();
  // x ↦ R (x + t − b′) + b′ = R (x − b_C) + b_C + t: the rotation pivots on the moved base.
  correction.translation() = movedBase - correction.linear() * axis.base_mm;
  return correction;
}

}  // namespace emtrust
