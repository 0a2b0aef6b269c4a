#include "Support/SyntheticDistortion.h"

#include <cmath>

namespace emtrust::testing {

Rigid3 SyntheticDistortion::Distort(const Rigid3& truth) const {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  for (const DistortionSource& source : sources_) {
    const Eigen::Vector3d away = truth.translation() - source.position_mm;
    const double distance_mm =
        std::sqrt(away.squaredNorm() + source.coreRadius_mm * source.coreRadius_mm);
    const double decay = std::pow(50.0 / distance_mm, 3.0);
    const Eigen::Vector3d radial = away / distance_mm;
    const Eigen::Vector3d tilted =
        Eigen::AngleAxisd(RadFromDeg(30.0), source.rotationAxis.normalized()) * radial;
    offset += source.translationAt50mm_mm * decay * tilted;
    turn = Eigen::AngleAxisd(RadFromDeg(source.rotationAt50mm_deg * decay),
                             source.rotationAxis.normalized()) *
           turn;
  }
  Rigid3 measured = Rigid3::Identity();
  measured.linear() = turn * truth.linear();
  measured.translation() = truth.translation() + offset;
  return measured;
}

}  // namespace emtrust::testing
