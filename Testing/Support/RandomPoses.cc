#include "Support/RandomPoses.h"

#include <cmath>

namespace emtrust::testing {

Eigen::Matrix3d RandomRotation(Random& random) {
  std::normal_distribution<double> gauss;
  Eigen::Quaterniond q(gauss(random), gauss(random), gauss(random), gauss(random));
  return q.normalized().toRotationMatrix();
}

Eigen::Vector3d RandomUnitVector(Random& random) {
  std::normal_distribution<double> gauss;
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
  } while (v.norm() < 1e-9);
  return v.normalized();
}

Eigen::Matrix3d RandomRotationUpTo(Random& random, double maxAngle_rad) {
  std::uniform_real_distribution<double> angle(0.0, maxAngle_rad);
  return Eigen::AngleAxisd(angle(random), RandomUnitVector(random)).toRotationMatrix();
}

Rigid3 RandomPose(Random& random, double halfRange_mm) {
  std::uniform_real_distribution<double> coordinate(-halfRange_mm, halfRange_mm);
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = RandomRotation(random);
  pose.translation() = Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
  return pose;
}

Rigid3 RandomNoise(Random& random, double translationRms_mm, double rotationRms_rad) {
  // Each component gets RMS/√3 so that the 3D vector has the stated RMS; likewise the rotation
  // vector, whose norm is the rotation angle.
  std::normal_distribution<double> translation(0.0, translationRms_mm / std::sqrt(3.0));
  std::normal_distribution<double> rotation(0.0, rotationRms_rad / std::sqrt(3.0));
  const Eigen::Vector3d rotationVector(rotation(random), rotation(random), rotation(random));
  Rigid3 noise = Rigid3::Identity();
  const double angle = rotationVector.norm();
  if (angle > 0.0)
    noise.linear() = Eigen::AngleAxisd(angle, rotationVector / angle).toRotationMatrix();
  noise.translation() =
      Eigen::Vector3d(translation(random), translation(random), translation(random));
  return noise;
}

}  // namespace emtrust::testing
