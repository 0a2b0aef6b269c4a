#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "Core/Geometry/BendingModel.h"

namespace emtrust {

// What the nearest-bending search needs: the calibrated model, the range its sweep covered,
// and the noise of a tip pose against the model (per pose, as RMS of the position's and the
// rotation's size; each of the three axes carries a third of the square).
struct TipModelFitSettings {
  BendingModel model;
  Bending minimum{-1.0, -1.0};
  Bending maximum{1.0, 1.0};
  double noise_mm = 2.0;
  double noise_deg = 0.7;
  int maxIterations = 20;
};

// The noise of one estimate of the tip against the model, as TipModelFitSettings states it.
struct FitNoise {
  double position_mm = 2.0;
  double rotation_deg = 0.7;
};
inline FitNoise NoiseOf(const TipModelFitSettings& settings) {
  return {settings.noise_mm, settings.noise_deg};
}

// The reachable tip pose nearest to a measured one.
struct TipModelFit {
  Bending bending;
  Rigid3 tipModelToTracker = Rigid3::Identity();
  // The part of the measured pose no bending explains: its position's and rotation's size.
  double residual_mm = 0.0;
  double residual_deg = 0.0;
  // The weighted squared residual (noise units, ~4 degrees of freedom on clean data), the part
  // of it that is the rotation's, and the information about the bending it came from (JᵀJ in
  // noise units, rad⁻²).
  double chiSquare = 0.0;
  double rotationChiSquare = 0.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  // The fit stopped on the edge of the range it may search: the measured tip asks for more
  // bending than the calibration covered.
  bool onRangeEdge = false;
  int iterations = 0;
};

// The bending the model needs to come nearest to `tipToTracker` from the shaft at
// `shaftToTracker` (Feuerstein et al., IEEE TMI 2009: a tip pose no bending can reach is in
// error): Gauss–Newton with Levenberg damping over the two parameters from `start`, the steps
// held inside the calibrated range (with 5° to spare). The position residual is the distance in
// mm over the noise; the rotation residual is twice the vector part of the error quaternion,
// 2 sin(θ/2) along its axis: like the angle near zero, but its square rises all the way to
// θ = 180°, so a tip turned right round is far, not near (the sine of the angle, which falls
// back to zero there, gave false minima at 150–180°). Exact derivatives by dual numbers;
// allocates nothing. This is the local step: TipModelSearch finds the global minimum.
void FitTipModel(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                 const Rigid3& tipToTracker, const Bending& start, TipModelFit* fit);

// The global minimum over the calibrated range, whatever the previous sample was: the cost is
// evaluated on a grid over the range (its nodes' model poses computed once, so a node costs a
// dozen products), Gauss–Newton runs from the grid's lowest local minima — which covers both
// senses of a bending and every basin wider than a grid step — and from the warm start where
// one is given, and the lowest fit is kept. Allocates nothing.
class TipModelSearch {
 public:
  static constexpr int kMaxNodesPerAxis = 16;
  static constexpr double kMaxStep_rad = 10.0 * M_PI / 180.0;
  static constexpr int kMaxStarts = 3;  // grid minima followed, lowest first

  explicit TipModelSearch(const TipModelFitSettings& settings);

  // `warm` may be null. The settings' noise, or an estimate's own.
  void Fit(const Rigid3& shaftToTracker, const Rigid3& tipToTracker, const Bending* warm,
           TipModelFit* fit) const;
  void Fit(const Rigid3& shaftToTracker, const Rigid3& tipToTracker, const Bending* warm,
           const FitNoise& noise, TipModelFit* fit) const;

  const TipModelFitSettings& settings() const { return settings_; }
  int nodesPerAxis() const { return nodesPerAxis_; }

 private:
  // A grid node's model pose, TipToBendBase.
  struct Node {
    Eigen::Vector3d position_mm;
    Eigen::Quaterniond rotation;
  };
  int Starts(const Rigid3& tipToBendBase, const FitNoise& noise,
             std::array<Bending, kMaxStarts>* starts) const;

  TipModelFitSettings settings_;
  int nodesPerAxis_ = 0;
  Bending first_;  // node (0, 0)
  Bending step_;
  std::array<Node, kMaxNodesPerAxis * kMaxNodesPerAxis> nodes_;
};

// ∂(tip position)/∂(a, b) at `bending`, in Tracker axes (mm/rad): what carries the bending's
// uncertainty to the position's.
Eigen::Matrix<double, 3, 2> TipPositionJacobian(const TipModelFitSettings& settings,
                                                const Rigid3& shaftToTracker,
                                                const Bending& bending);

// Whether the measured tip is bent further than the range the search covers (the calibrated
// one with its margin): its rotation from the section's end is a bending — its turn about the
// section's axis within `rotationChiSquareLimit` of `noise`, as the rotation test — whose
// (a, b) lies outside that range.
bool BendingBeyondRange(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                        const Rigid3& tipToTracker, const FitNoise& noise,
                        double rotationChiSquareLimit);

// A start from the rotation alone: the bending whose rotation matches the measured one (the
// arc's rotation vector is (−b, a, 0) in the base frame), not held to the range.
Bending BendingFromRotation(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                            const Rigid3& tipToTracker);

}  // namespace emtrust
