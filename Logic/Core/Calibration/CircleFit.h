#pragma once

#include <Eigen/Core>
#include <vector>

namespace emtrust {

struct CircleFitOptions {
  // A point is an outlier when its distance from the fitted circle exceeds this many robust
  // standard deviations (1.4826 · median absolute residual) of the inliers' residuals...
  double outlierSigmas = 3.0;
  // ...and this floor, so that noise-free data keeps every point.
  double minOutlierDistance_mm = 0.5;
  int maxRejectionRounds = 5;
  int maxRefinementIterations = 30;
};

// A circle in 3D: centre, unit normal of its plane (sign arbitrary), radius, and how well the
// points fit it.
struct Circle3 {
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius_mm = 0.0;
  double residualRms_mm = 0.0;  // RMS 3D distance of the inliers from the circle
  double arc_deg = 0.0;         // 360° minus the largest angular gap between inliers
  int inliers = 0;
  int outliers = 0;
};

// Fits a circle to points in 3D: plane by principal components, an algebraic (Kåsa) circle in
// that plane to start, then Gauss–Newton on the 3D geometric distance (centre, normal and
// radius together); points farther than the options allow are rejected and the fit repeated.
// Throws InputError naming `source` when fewer than 5 points are given or remain, or when the
// points are collinear.
Circle3 FitCircle3(const std::vector<Eigen::Vector3d>& points_mm, const char* source,
                   const CircleFitOptions& options = {});

// Distance of a point from a circle in 3D: from its in-plane offset ρ to the centre and its
// height h above the plane, √((ρ − r)² + h²).
double DistanceFromCircle_mm(const Circle3& circle, const Eigen::Vector3d& point_mm);

}  // namespace emtrust
