#include "Core/Temporal/MotionSignal.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "Core/Geometry/InputError.h"

namespace emtrust {

Eigen::Vector3d PrincipalAxis(const std::vector<Eigen::Vector3d>& positions_mm) {
  if (positions_mm.empty()) return Eigen::Vector3d::UnitX();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : positions_mm) mean += p;
  mean /= static_cast<double>(positions_mm.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : positions_mm) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d axis = solver.eigenvectors().col(2);  // eigenvalues ascend
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  return axis(largest) < 0.0 ? Eigen::Vector3d(-axis) : axis;
}

MotionSignal PrincipalAxisSignal(const std::vector<double>& time_s,
                                 const std::vector<Eigen::Vector3d>& positions_mm) {
  if (time_s.size() != positions_mm.size()) {
    throw InputError("principal-axis signal", "positions", std::to_string(time_s.size()),
                     std::to_string(positions_mm.size()));
  }
  if (positions_mm.size() < 2) {
    throw InputError("principal-axis signal", "positions", "at least 2",
                     std::to_string(positions_mm.size()));
  }
  const Eigen::Vector3d axis = PrincipalAxis(positions_mm);
  MotionSignal signal;
  signal.time_s = time_s;
  signal.value.reserve(positions_mm.size());
  for (const Eigen::Vector3d& p : positions_mm) signal.value.push_back(axis.dot(p));
  return signal;
}

double RmsAboutMean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace emtrust
