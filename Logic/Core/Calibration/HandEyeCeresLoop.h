#pragma once

// Pieces shared by the two Ceres refinements (HandEyeRefinement, HandEyeStaticRefinement):
// the templated loop of eq. 1 and rigid transforms as parameter blocks. Private to the library.

#include <ceres/problem.h>
#include <ceres/rotation.h>
#include <ceres/solver.h>

#include <Eigen/Geometry>

#include "Core/Calibration/HandEyeRefinement.h"
#include "Core/Geometry/RigidTransform.h"

namespace emtrust::handeye_internal {

// The loop T_δ = B⁻¹ · Y⁻¹ · P · X of eq. 1 as (t_δ; θ_δ), with B = ShaftToEmTracker,
// P = ShaftBodyToEmBody, t_δ its translation (mm) and θ_δ its rotation vector (rad).
// t_δ = R_B⁻¹ R_Yᵀ (R_P x + p − y) + t_B⁻¹ is where the Shaft origin lands after going round
// the loop, and R_δ = R_B⁻¹ R_Yᵀ R_P R_X.
template <typename T>
Eigen::Matrix<T, 6, 1> Loop(const Eigen::Quaternion<T>& rP, const Eigen::Matrix<T, 3, 1>& tP,
                            const Eigen::Quaternion<T>& rX, const Eigen::Matrix<T, 3, 1>& tX,
                            const Eigen::Quaternion<T>& rY, const Eigen::Matrix<T, 3, 1>& tY,
                            const Eigen::Quaterniond& rBInverse, const Eigen::Vector3d& tBInverse) {
  const Eigen::Quaternion<T> yInverse = rY.conjugate(), rB = rBInverse.cast<T>();
  const Eigen::Quaternion<T> rDelta = rB * yInverse * rP * rX;
  const Eigen::Matrix<T, 3, 1> shaftFromEmTracker = rP * tX + tP - tY;  // EmBody axes
  Eigen::Matrix<T, 6, 1> loop;
  loop.template head<3>() = rB * (yInverse * shaftFromEmTracker) + tBInverse.cast<T>();
  const T wxyz[4] = {rDelta.w(), rDelta.x(), rDelta.y(), rDelta.z()};
  ceres::QuaternionToAngleAxis(wxyz, loop.data() + 3);
  return loop;
}

// A rigid transform as Ceres parameter blocks: an Eigen quaternion (x, y, z, w) and a vector.
struct PoseParameters {
  explicit PoseParameters(const Rigid3& pose)
      : rotation(Eigen::Quaterniond(pose.linear())), translation(pose.translation()) {}
  Rigid3 ToRigid() const { return MakeRigid(rotation, translation); }
  Eigen::Quaterniond rotation;
  Eigen::Vector3d translation;
};

// Dense LM to tight tolerances: the problems are small (12 or 18 parameters), and the result is
// compared at 1e-9 on noise-free data.
inline ceres::Solver::Options SolverOptions(int maxIterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = maxIterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  return options;
}

// Solves `problem` and fills the cost and convergence figures of `result`, which both refinements
// report alike.
inline void SolveInto(ceres::Problem* problem, int maxIterations, HandEyeRefinement* result) {
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(maxIterations), problem, &summary);
  result->initialCost = summary.initial_cost;
  result->finalCost = summary.final_cost;
  result->iterations = static_cast<int>(summary.iterations.size()) - 1;
  result->converged = summary.termination_type == ceres::CONVERGENCE;
}

}  // namespace emtrust::handeye_internal
