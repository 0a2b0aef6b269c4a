// The bending model of the flexible tip and its calibration from a sweep, against ground truth:
// noise-free to 1e-9 for a continuum section and for a hinge, noisy within bounds from the
// injected noise, and the sweeps it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "Core/Calibration/BendingCalibration.h"
#include "Core/Geometry/InputError.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;

// A transducer's sensors: the shaft sensor on the surface 10 mm before the section, turned a
// little, the tip sensor 8 mm after it.
BendingModel TrueModel(double length_mm) {
  testing::Random random(3);
  BendingModel model;
  model.bendBaseToShaft.linear() = testing::RandomRotationUpTo(random, RadFromDeg(20.0));
  model.bendBaseToShaft.translation() = Eigen::Vector3d(5.85, 0.4, 10.0);
  model.tipToBendEnd.linear() = testing::RandomRotationUpTo(random, RadFromDeg(30.0));
  model.tipToBendEnd.translation() = Eigen::Vector3d(-5.85, 0.3, 8.0);
  model.length_mm = length_mm;
  return model;
}

// Both wheels through ±70° on a Lissajous path, as a sweep by hand does, each pose with its
// mirror (−a, −b): the sweep's mean rotation is then exactly straight, where the calibration
// holds a section's weakly observable straight pose unless the data say otherwise.
std::vector<Bending> Sweep(int samples) {
  std::vector<Bending> sweep;
  for (int i = 0; i < samples / 2; ++i) {
    const double t = double(i) / (samples / 2);
    const Bending b{RadFromDeg(70.0) * std::sin(2 * kPi * 3 * t),
                    RadFromDeg(70.0) * std::sin(2 * kPi * 4 * t + 0.5)};
    sweep.push_back(b);
    sweep.push_back({-b.a_rad, -b.b_rad});
  }
  return sweep;
}

std::vector<Rigid3> Poses(const BendingModel& model, const std::vector<Bending>& sweep) {
  std::vector<Rigid3> poses;
  for (const Bending& b : sweep) poses.push_back(TipToShaftOf(model, b));
  return poses;
}

void ExpectRecovered(const BendingModel& truth, const BendingCalibrationResult& found,
                     std::vector<Bending> sweep, double position_mm, double angle_rad) {
  double turn = 0.0;
  BendingModel canonical = Canonical(truth, &turn);
  for (Bending& b : sweep) b = Turned(b, turn);
  CentreHinge(&canonical, &sweep);
  EXPECT_TRUE(
      PosesNear(found.model.bendBaseToShaft, canonical.bendBaseToShaft, position_mm, angle_rad));
  EXPECT_TRUE(PosesNear(found.model.tipToBendEnd, canonical.tipToBendEnd, position_mm, angle_rad));
  EXPECT_NEAR(found.model.length_mm, canonical.length_mm, position_mm);
  for (std::size_t i = 0; i < sweep.size(); i += 37) {
    EXPECT_NEAR(found.fitted[i].a_rad, sweep[i].a_rad, angle_rad) << i;
    EXPECT_NEAR(found.fitted[i].b_rad, sweep[i].b_rad, angle_rad) << i;
  }
}

TEST(BendingModelTest, CanonicalFormGivesTheSamePoses) {
  const BendingModel model = TrueModel(30.0);
  double turn = 0.0;
  const BendingModel canonical = Canonical(model, &turn);
  EXPECT_GT(std::abs(turn), 1e-3) << "the test model has a roll to remove";
  EXPECT_NEAR(canonical.bendBaseToShaft.linear().col(2).dot(model.bendBaseToShaft.linear().col(2)),
              1.0, 1e-12);
  for (const Bending& b : Sweep(40)) {
    EXPECT_TRUE(
        PosesNear(TipToShaftOf(canonical, Turned(b, turn)), TipToShaftOf(model, b), 1e-9, 1e-12));
  }
}

TEST(BendingModelTest, StraightIsTheSectionsLengthAlongItsAxisAndSmoothThroughIt) {
  const Rigid3 straight = BendEndToBendBase({0.0, 0.0}, 30.0);
  EXPECT_TRUE(PosesNear(straight,
                        MakeRigid(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 30.0)),
                        1e-12, 1e-12));
  // Either side of the series' switch at θ² = 1e-8 the arc agrees to rounding.
  const Rigid3 below = BendEndToBendBase({0.99e-4, 0.0}, 30.0);
  const Rigid3 above = BendEndToBendBase({1.01e-4, 0.0}, 30.0);
  // x = L (1 − cos a)/a ≈ L a / 2 there: the two differ by L/2 · 0.02e-4 (z by far less).
  EXPECT_NEAR((below.translation() - above.translation()).norm(), 15.0 * 0.02e-4, 1e-9);
  // A quarter turn ends (2L/π)(1, 0, 1) from the base, turned by 90° about y.
  const Rigid3 quarter = BendEndToBendBase({kPi / 2, 0.0}, 30.0);
  EXPECT_NEAR((quarter.translation() - Eigen::Vector3d(60.0 / kPi, 0, 60.0 / kPi)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(quarter.linear()(0, 2), 1.0, 1e-12);
}

TEST(BendingCalibrationTest, RecoversAContinuumSectionNoiseFree) {
  const BendingModel truth = TrueModel(30.0);
  const std::vector<Bending> sweep = Sweep(400);
  const BendingCalibrationResult found = CalibrateBending(Poses(truth, sweep));
  ExpectRecovered(truth, found, sweep, 1e-9, 1e-9);
  EXPECT_LT(found.residualRms_mm, 1e-9);
  // The range is the canonical plane's: the sweep's ±70° turned by the base's roll.
  EXPECT_GT(DegFromRad(found.maximum.a_rad), 60.0);
  EXPECT_LT(DegFromRad(found.minimum.b_rad), -60.0);
}

// A hinge's straight pose is the sweep's mean (CentreHinge), so the truth is compared in that form.
TEST(BendingCalibrationTest, RecoversAHingeNoiseFree) {
  const BendingModel truth = TrueModel(0.0);
  const std::vector<Bending> sweep = Sweep(400);
  const BendingCalibrationResult found = CalibrateBending(Poses(truth, sweep));
  ExpectRecovered(truth, found, sweep, 1e-9, 1e-9);
}

// With the EM tracker's noise on both sensors (1.4 mm, 0.5° each: 1.98 mm, 0.71° on their
// relative pose) over 1200 samples. A constant-curvature arc differs from a hinge at its middle
// only by O(L θ³) (the pseudo-rigid-body approximation), and a hinge's straight pose is free
// (CentreHinge): so under noise the straight pose, and with it each mount's own pose, is weakly
// determined (here 7° off), while what the data do determine — the length and the poses the
// model gives over the sweep, which the tip estimate uses — is checked against the truth. The
// fitted poses keep the part of the noise along the model's two bending directions, which take up
// mostly position: at most 1.98 / √3 mm, and no more than the injected 0.71°.
TEST(BendingCalibrationTest, NoisySweepStaysWithinTheNoisesBounds) {
  const BendingModel truth = TrueModel(30.0);
  const std::vector<Bending> sweep = Sweep(1200);
  testing::Random random(11);
  const std::vector<Rigid3> exact = Poses(truth, sweep);
  std::vector<Rigid3> poses = exact;
  for (Rigid3& pose : poses) pose = pose * testing::RandomNoise(random, 1.98, RadFromDeg(0.71));
  const BendingCalibrationResult found = CalibrateBending(poses);
  EXPECT_NEAR(found.model.length_mm, 30.0, 1.0);
  double squares_mm2 = 0.0, squares_rad2 = 0.0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const Rigid3 error = exact[i].inverse() * TipToShaftOf(found.model, found.fitted[i]);
    squares_mm2 += error.translation().squaredNorm();
    squares_rad2 += RotationAngle(error) * RotationAngle(error);
  }
  const double rms_mm = std::sqrt(squares_mm2 / double(exact.size()));
  const double rms_deg = DegFromRad(std::sqrt(squares_rad2 / double(exact.size())));
  std::printf("noisy: L %.3f mm, residual %.3f mm %.3f deg, fitted poses off by %.3f mm %.3f deg\n",
              found.model.length_mm, found.residualRms_mm, found.residualRms_deg, rms_mm, rms_deg);
  EXPECT_LT(rms_mm, 1.5 * 1.98 / std::sqrt(3.0));
  EXPECT_LT(rms_deg, 0.71);
  EXPECT_LT(found.residualRms_mm, 1.98);
}

TEST(BendingCalibrationTest, RefusesSweepsThatCannotCalibrate) {
  const BendingModel truth = TrueModel(30.0);
  EXPECT_THROW(CalibrateBending(Poses(truth, Sweep(20))), InputError);  // too few
  // One wheel only: the tip bends in one plane, the other parameter is never swept.
  std::vector<Bending> oneWay = Sweep(400);
  for (Bending& b : oneWay) b.b_rad = 0.0;
  try {
    CalibrateBending(Poses(truth, oneWay));
    ADD_FAILURE() << "a one-wheel sweep was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("each way"), std::string::npos) << error.what();
  }
  // Poses no bending explains: the tip sensor loose, jumping 15 mm.
  std::vector<Rigid3> loose = Poses(truth, Sweep(400));
  for (std::size_t i = 0; i < loose.size(); i += 2) loose[i].translation().x() += 15.0;
  try {
    CalibrateBending(loose);
    ADD_FAILURE() << "poses no bending explains were accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("residual"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace emtrust
