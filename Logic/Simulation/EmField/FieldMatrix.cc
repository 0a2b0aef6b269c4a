#include "Simulation/EmField/FieldMatrix.h"

#include <algorithm>

#include "Simulation/EmField/DipoleField.h"

namespace emtrust {
namespace {

// Image of the transmitter (unit coils at the origin, moments I) in the plate: mirrored position
// o' = 2 (p0·n) n, moments κ (2 n nᵀ − I) (see Plate).
Eigen::Matrix3d PlateImageFields(const Eigen::Vector3d& position_mm, const Plate& plate) {
  const Eigen::Vector3d n = plate.normal.normalized();
  const Eigen::Vector3d imagePosition_mm = 2.0 * plate.point_mm.dot(n) * n;
  const Eigen::Matrix3d imageMoments =
      plate.reflection * (2.0 * n * n.transpose() - Eigen::Matrix3d::Identity());
  return DipoleKernel(position_mm - imagePosition_mm) * imageMoments;
}

// Point of the rod's axis segment nearest to `position_mm`.
Eigen::Vector3d NearestAxisPoint(const Eigen::Vector3d& position_mm, const Rod& rod) {
  const Eigen::Vector3d axis_mm = rod.end_mm - rod.start_mm;
  const double length2 = axis_mm.squaredNorm();
  const double fraction =
      length2 > 0.0 ? std::clamp((position_mm - rod.start_mm).dot(axis_mm) / length2, 0.0, 1.0)
                    : 0.0;
  return rod.start_mm + fraction * axis_mm;
}

// First-order (Born) scattering: the primary coil fields K(c) at the induced point c magnetise
// the rod, m_k = α K(c) e_k, and each induced moment re-radiates, K(x − c) m_k. Multiple
// scattering (rod ↔ plate, rod ↔ rod) is a higher order in α and left out.
Eigen::Matrix3d RodInducedFields(const Eigen::Vector3d& position_mm, const Rod& rod) {
  const Eigen::Vector3d induced_mm = NearestAxisPoint(position_mm, rod);
  Eigen::Vector3d offset_mm = position_mm - induced_mm;
  const double radius_mm = 0.5 * rod.diameter_mm;
  const double distance_mm = offset_mm.norm();
  if (distance_mm < radius_mm) {
    // Inside the steel cannot happen physically; keep the field finite and continuous.
    offset_mm = distance_mm > 0.0 ? (radius_mm / distance_mm) * offset_mm
                                  : Eigen::Vector3d(radius_mm, 0.0, 0.0);
  }
  return rod.polarizability_mm3 * DipoleKernel(offset_mm) * DipoleKernel(induced_mm);
}

}  // namespace

Eigen::Matrix3d CoilFields(const Eigen::Vector3d& position_mm, const EmFieldScene& scene) {
  Eigen::Matrix3d fields = DipoleKernel(position_mm);  // unit coil moments: K(t) I
  if (scene.plate) fields += PlateImageFields(position_mm, *scene.plate);
  for (const Rod& rod : scene.rods) fields += RodInducedFields(position_mm, rod);
  return fields;
}

Eigen::Matrix3d FieldMatrix(const Rigid3& sensorToEmTracker, const EmFieldScene& scene) {
  return sensorToEmTracker.linear().transpose() *
         CoilFields(sensorToEmTracker.translation(), scene);
}

}  // namespace emtrust
