#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace emtrust {

// A 1-D position over time that temporal calibration compares between two streams: the
// translation of a tracked transform along its principal motion axis (mm), or a per-frame image
// measurement such as the depth of a reflector (px).
struct MotionSignal {
  std::vector<double> time_s;  // non-decreasing
  std::vector<double> value;   // same length as time_s
  std::string unit = "mm";     // for messages: "mm" or "px"
};

// Which way the positions moved most: the unit eigenvector of the largest eigenvalue of their
// covariance (PCA). Its sign is fixed so that its largest component is positive, which makes
// the result reproducible; temporal calibration tries both signs anyway, because two streams'
// axes (a tracker's and an image's depth) have no common orientation.
Eigen::Vector3d PrincipalAxis(const std::vector<Eigen::Vector3d>& positions_mm);

// The positions projected on their principal axis, about their mean, in mm. Throws InputError
// when there are fewer than two positions or the sizes differ.
MotionSignal PrincipalAxisSignal(const std::vector<double>& time_s,
                                 const std::vector<Eigen::Vector3d>& positions_mm);

// Root mean square of the values about their mean (the motion's amplitude); 0 when empty.
double RmsAboutMean(const std::vector<double>& values);

}  // namespace emtrust
