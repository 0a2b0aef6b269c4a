#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "DistortionTestScenes.h"
#include "Simulation/EmField/FieldMatrix.h"

namespace emtrust {
namespace {

using testing::ErrorOf;
using testing::MidVolumeSensor;
using testing::PoseError;
using testing::RodPassing;
using testing::SceneWithRod;

// Least-squares slope of log(values) against log(distances).
double LogLogSlope(const std::vector<double>& distances, const std::vector<double>& values) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(distances.size());
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const double x = std::log(distances[i]), y = std::log(values[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

const std::vector<double> kDistances_mm = {20, 25, 30, 40, 50, 60, 70, 80, 90, 100};

TEST(RodDistortionTest, FieldPerturbationFallsOffAsTheInverseCube) {
  // ΔF = Rᵀ α K(d n̂) K(c) = α d⁻³ · Rᵀ K(n̂) K(c): an exact d⁻³ times the primary field K(c) at
  // the induced point c = t + d n̂. Over 20–100 mm, |c| changes by a factor ρ, ‖K(c)‖ ∝ |c|⁻³ by
  // ρ³, and a factor that changes by q over a distance ratio of 5 moves a log-log slope by at most
  // |ln q| / ln 5. With n̂ nearly orthogonal to t, ρ is close to one: that is the tolerance
  // (plus 0.02 for the turn of ĉ, at most atan(100/280) ≈ 20°, which reshapes K(c) slightly).
  const Rigid3 pose = MidVolumeSensor();
  const Eigen::Matrix3d free = FieldMatrix(pose, {});
  std::vector<double> perturbations;
  for (double d_mm : kDistances_mm) {
    perturbations.push_back(
        (FieldMatrix(pose, SceneWithRod(RodPassing(pose.translation(), d_mm))) - free).norm());
  }
  const Eigen::Vector3d t = pose.translation();
  const double rho =
      (t + 100.0 * Eigen::Vector3d::UnitZ()).norm() / (t + 20.0 * Eigen::Vector3d::UnitZ()).norm();
  const double tolerance = 3.0 * std::abs(std::log(rho)) / std::log(5.0) + 0.02;
  EXPECT_NEAR(LogLogSlope(kDistances_mm, perturbations), -3.0, tolerance);
}

TEST(RodDistortionTest, PoseErrorGrowsAsTheRodApproaches) {
  // The pose error is the part of ΔF that a pose change can explain. ΔF's leading term
  // α d⁻³ K(n̂) K(t) is a traceless symmetric map applied to the free-space fields, which neither
  // a rotation (skew) nor a change of range (isotropic) can produce, so much of it stays in the
  // residual; the primary field's change along the rod, α d⁻³ K(n̂) d ∂K(t) + O(d²), is what
  // moves the pose. So the pose error falls between d⁻¹ and d⁻³ and faster than d⁻¹ (README.md).
  const Rigid3 pose = MidVolumeSensor();
  std::vector<double> errors_mm;
  for (double d_mm : kDistances_mm) {
    errors_mm.push_back(
        ErrorOf(pose, SceneWithRod(RodPassing(pose.translation(), d_mm))).position_mm);
  }
  for (std::size_t i = 1; i < errors_mm.size(); ++i) EXPECT_LT(errors_mm[i], errors_mm[i - 1]);
  const double slope = LogLogSlope(kDistances_mm, errors_mm);
  EXPECT_LT(slope, -1.0);
  EXPECT_GT(slope, -3.3);  // −3 plus the nonlinearity of the solve at 20 mm
}

TEST(RodDistortionTest, ErrorsAreInTheDocumentedRanges) {
  // README.md, default α: a rod 20 mm from the sensor gives 3–11 mm and 1–5°, depending on the
  // side it passes (largest between sensor and transmitter, where the primary field is
  // strongest); at 100 mm, 0.02–0.5 mm.
  const Rigid3 pose = MidVolumeSensor();
  const Eigen::Vector3d sides[] = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX()};
  for (const Eigen::Vector3d& side : sides) {
    const PoseError near = ErrorOf(pose, SceneWithRod(RodPassing(pose.translation(), 20.0, side)));
    EXPECT_GT(near.position_mm, 2.0);
    EXPECT_LT(near.position_mm, 15.0);
    EXPECT_GT(DegFromRad(near.rotation_rad), 0.5);
    EXPECT_LT(DegFromRad(near.rotation_rad), 6.0);
    const PoseError far = ErrorOf(pose, SceneWithRod(RodPassing(pose.translation(), 100.0, side)));
    EXPECT_GT(far.position_mm, 0.01);
    EXPECT_LT(far.position_mm, 0.5);
  }
}

TEST(RodDistortionTest, TwoSensorsCloseTogetherSeeSimilarErrors) {
  // Shaft and tip sensors of the transducer, 20 mm apart along the rod, the rod 40 mm away: the
  // distortion varies over the rod distance (tens of mm), so the two errors nearly agree. This
  // is what the paper's redundancy-based correction relies on.
  const Rigid3 shaft = MidVolumeSensor();
  Rigid3 tip = shaft;
  tip.translation() += Eigen::Vector3d(0.0, 20.0, 0.0);
  const EmFieldScene scene =
      SceneWithRod(RodPassing(shaft.translation() + Eigen::Vector3d(0, 10, 0), 40.0));
  const PoseError shaftError = ErrorOf(shaft, scene);
  const PoseError tipError = ErrorOf(tip, scene);
  EXPECT_GT(shaftError.position_mm, 0.2);
  EXPECT_LT((shaftError.translation_mm - tipError.translation_mm).norm(),
            0.25 * std::min(shaftError.position_mm, tipError.position_mm));
}

TEST(RodDistortionTest, ASensorTouchingTheRodGetsAFlaggedButBoundedPose) {
  // Within a few millimetres of the axis the induced field is as strong as the primary one: no
  // pose explains the measurement, as with a real tracker. The solver must say so and stay within
  // the range band the field strength allows instead of running away.
  const Rigid3 pose = MidVolumeSensor();
  for (double d_mm : {0.0, 3.0, 6.0}) {
    PoseFit fit;
    const Rigid3 measured =
        MeasuredPose(pose, SceneWithRod(RodPassing(pose.translation(), d_mm)), &fit);
    EXPECT_TRUE(measured.matrix().allFinite());
    EXPECT_LT(measured.translation().norm(), 3.0 * pose.translation().norm());
    EXPECT_GT(measured.translation().norm(), pose.translation().norm() / 3.0);
    EXPECT_TRUE(!fit.converged || fit.relativeResidual > 0.1) << "d = " << d_mm << " mm";
  }
}

// The largest pose error a rod at `distance_mm` causes, over the sides it may pass the sensor.
PoseError LargestErrorAround(const Rigid3& pose, double distance_mm) {
  PoseError largest{Eigen::Vector3d::Zero(), 0.0, 0.0};
  for (int i = 0; i < 16; ++i) {
    const double angle_rad = 2.0 * kPi * i / 16;
    const Eigen::Vector3d side(std::cos(angle_rad), 0.0, std::sin(angle_rad));
    const PoseError error =
        ErrorOf(pose, SceneWithRod(RodPassing(pose.translation(), distance_mm, side)));
    largest.position_mm = std::max(largest.position_mm, error.position_mm);
    largest.rotation_rad = std::max(largest.rotation_rad, error.rotation_rad);
  }
  return largest;
}

TEST(RodDistortionTest, ErrorsVarySmoothlyWithTheSensorPose) {
  // The pose error is a fixed linear image (the solver's pseudo-inverse) of the rod's field
  // perturbation ΔF, for ΔF small. ΔF is a dipole field, turning and scaling on the length scale
  // of the distance d: a step s changes it by about 3 |s| / d of itself. Its image can change by
  // that fraction of the largest image any ΔF of that size has, E (the largest error over the
  // sides the rod may pass), even where the error itself is small. Allow twice 3 E |s| / d.
  const Rigid3 start = MidVolumeSensor();
  const double distance_mm = 25.0;  // the path below only moves away from the rod
  const EmFieldScene scene = SceneWithRod(RodPassing(start.translation(), distance_mm));
  const PoseError scale = LargestErrorAround(start, distance_mm);
  const Eigen::Vector3d step_mm(0.1, 0.05, -0.02);
  const double fraction = 2.0 * 3.0 * step_mm.norm() / distance_mm;
  PoseError previous = ErrorOf(start, scene);
  for (int step = 1; step <= 100; ++step) {
    Rigid3 pose = start;
    pose.translation() += step * step_mm;
    const PoseError error = ErrorOf(pose, scene);
    EXPECT_LT((error.translation_mm - previous.translation_mm).norm(),
              fraction * scale.position_mm);
    EXPECT_LT(std::abs(error.rotation_rad - previous.rotation_rad), fraction * scale.rotation_rad);
    EXPECT_GT(error.position_mm, 0.5);
    EXPECT_GT(DegFromRad(error.rotation_rad), 0.1);
    previous = error;
  }
}

}  // namespace
}  // namespace emtrust
