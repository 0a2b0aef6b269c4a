#include "Core/Geometry/BendingModel.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace emtrust {

Rigid3 BendEndToBendBase(const Bending& bending, double length_mm) {
  double rotationVector[3];
  double translation[3];
  ArcEnd(bending.a_rad, bending.b_rad, length_mm, rotationVector, translation);
  const Eigen::Vector3d w(rotationVector[0], rotationVector[1], rotationVector[2]);
  Rigid3 end = Rigid3::Identity();
  if (w.norm() > 0.0) end.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  end.translation() = Eigen::Vector3d(translation[0], translation[1], translation[2]);
  return end;
}

Rigid3 TipToShaftOf(const BendingModel& model, const Bending& bending) {
  return model.bendBaseToShaft * BendEndToBendBase(bending, model.length_mm) * model.tipToBendEnd;
}

BendingModel Canonical(const BendingModel& model, double* planeTurn_rad) {
  const Eigen::Matrix3d& rotation = model.bendBaseToShaft.linear();
  const Eigen::Matrix3d tilt =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), rotation.col(2))
          .toRotationMatrix();
  // rotation = tilt · Rz(ψ): the roll ψ about the base's own z.
  const Eigen::Matrix3d roll = tilt.transpose() * rotation;
  const double psi = std::atan2(roll(1, 0), roll(0, 0));
  Rigid3 turn = Rigid3::Identity();
  turn.linear() = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  BendingModel canonical = model;
  canonical.bendBaseToShaft.linear() = tilt;
  canonical.tipToBendEnd = turn * model.tipToBendEnd;
  if (planeTurn_rad != nullptr) *planeTurn_rad = psi;
  return canonical;
}

Bending Turned(const Bending& bending, double planeTurn_rad) {
  const double c = std::cos(planeTurn_rad), s = std::sin(planeTurn_rad);
  return Bending{c * bending.a_rad - s * bending.b_rad, s * bending.a_rad + c * bending.b_rad};
}

void CentreHinge(BendingModel* model, std::vector<Bending>* bendings) {
  if (model->length_mm > 0.0) return;
  Recentre(model, bendings);
}

void Recentre(BendingModel* model, std::vector<Bending>* bendings) {
  if (bendings->empty()) return;
  // Swing quaternions have no z in their vector part: their mean (the scatter's principal
  // eigenvector) is a swing too, and so is its square root.
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  for (const Bending& b : *bendings) {
    const Eigen::Vector4d q = Eigen::Quaterniond(BendEndToBendBase(b, 0.0).linear()).coeffs();
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(scatter);
  Eigen::Quaterniond mean(Eigen::Vector4d(eigen.eigenvectors().col(3)));
  if (mean.w() < 0.0) mean.coeffs() = -mean.coeffs();
  const Eigen::Quaterniond half = Eigen::Quaterniond::Identity().slerp(0.5, mean.normalized());
  Rigid3 q = Rigid3::Identity();
  q.linear() = half.toRotationMatrix();
  model->bendBaseToShaft = model->bendBaseToShaft * q;
  model->tipToBendEnd = q * model->tipToBendEnd;
  for (Bending& b : *bendings) {
    const Eigen::AngleAxisd centred(q.linear().transpose() * BendEndToBendBase(b, 0.0).linear() *
                                    q.linear().transpose());
    const Eigen::Vector3d w = centred.angle() * centred.axis();
    b = Bending{w.y(), -w.x()};
  }
  double turn = 0.0;
  *model = Canonical(*model, &turn);
  for (Bending& b : *bendings) b = Turned(b, turn);
}

}  // namespace emtrust
