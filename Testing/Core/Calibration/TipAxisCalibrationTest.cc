#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "Core/Calibration/TipAxisCalibration.h"
#include "Core/Geometry/InputError.h"
#include "Core/Geometry/RigidTransform.h"

namespace emtrust {
namespace {

// The simulator's geometry: the axis 5.85 mm from the sensor, along its z, the cylinder's
// sensor 9 mm off the axis at two axial positions.
struct TrueAxis {
  Eigen::Vector3d direction = Eigen::Vector3d(0.05, -0.03, 1.0).normalized();
  // The foot of the perpendicular from the origin, as the calibration defines b.
  Eigen::Vector3d base_mm = Eigen::Vector3d(5.85, 0.0, 0.0) - 5.85 * direction.x() * direction;
};

std::vector<Eigen::Vector3d> Turn(const TrueAxis& axis, double axial_mm, double arc_deg, int n,
                                  double noise_mm, std::mt19937& random) {
  std::normal_distribution<double> noise(0.0, noise_mm);
  const Eigen::Vector3d e1 = axis.direction.unitOrthogonal();
  const Eigen::Vector3d e2 = axis.direction.cross(e1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double angle = RadFromDeg(arc_deg) * i / n + 0.3;
    const Eigen::Vector3d p = axis.base_mm + axial_mm * axis.direction +
                              9.0 * (std::cos(angle) * e1 + std::sin(angle) * e2);
    points.push_back(p + Eigen::Vector3d(noise(random), noise(random), noise(random)));
  }
  return points;
}

double AngleBetween_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return DegFromRad(std::atan2(a.cross(b).norm(), a.dot(b)));
}

TEST(TipAxisCalibrationTest, NoiseFreeTurnsGiveTheAxisExactly) {
  const TrueAxis truth;
  std::mt19937 random(1);
  const auto result = CalibrateTipAxis(Turn(truth, 35.0, 360.0, 160, 0.0, random),
                                       Turn(truth, 5.0, 360.0, 160, 0.0, random),
                                       Eigen::Vector3d(-5.85, 0.0, -18.0));
  EXPECT_LT((result.base_mm - truth.base_mm).norm(), 1e-9);
  EXPECT_LT((result.direction - truth.direction).norm(), 1e-9);
  EXPECT_NEAR(result.first.radius_mm, 9.0, 1e-9);
  EXPECT_LT(result.residualRms_mm, 1e-9);
  EXPECT_NEAR(result.first.arc_deg, 360.0 * 159.0 / 160.0, 1e-6);
}

TEST(TipAxisCalibrationTest, DirectionPointsAwayFromTheProximalPoint) {
  const TrueAxis truth;
  std::mt19937 random(2);
  // The flipped turn recorded first: the sign still comes from the shaft side.
  const auto result = CalibrateTipAxis(Turn(truth, 5.0, 360.0, 100, 0.0, random),
                                       Turn(truth, 35.0, 360.0, 100, 0.0, random),
                                       Eigen::Vector3d(-5.85, 0.0, -18.0));
  EXPECT_GT(result.direction.dot(truth.direction), 0.999);
}

// EM noise of 1.4 mm RMS in 3D (0.81 mm per axis) on 160 samples per turn: each centre is
// known to σ·√(2/N) ≈ 0.09 mm in its plane, the 30 mm between them to ≈ 0.13 mm, so d to
// ≈ 0.25° and b (≤ 35 mm from the centres) to ≈ 0.2 mm; the bounds are four times that.
// 4 % gross outliers (a sensor glitch, 12–15 mm off the circle's plane) must be rejected.
TEST(TipAxisCalibrationTest, NoisyTurnsWithOutliersStayWithinTheNoiseBound) {
  const TrueAxis truth;
  std::mt19937 random(3);
  const double sigma_mm = 1.4 / std::sqrt(3.0);
  for (int trial = 0; trial < 20; ++trial) {
    auto first = Turn(truth, 35.0, 360.0, 160, sigma_mm, random);
    auto second = Turn(truth, 5.0, 360.0, 160, sigma_mm, random);
    for (int k = 0; k < 6; ++k) {
      first[std::size_t(k * 25)] += 15.0 * truth.direction;
      second[std::size_t(k * 25 + 7)] -= 12.0 * truth.direction;
    }
    const auto result = CalibrateTipAxis(first, second, Eigen::Vector3d(-5.85, 0.0, -18.0));
    EXPECT_LT(AngleBetween_deg(result.direction, truth.direction), 1.0);
    EXPECT_LT((result.base_mm - truth.base_mm).norm(), 0.8);
    EXPECT_GE(result.first.outliers, 6);
    EXPECT_GE(result.second.outliers, 6);
    EXPECT_NEAR(result.residualRms_mm, 1.4, 0.4);
  }
}

TEST(TipAxisCalibrationTest, TooLittleArcIsRefused) {
  const TrueAxis truth;
  std::mt19937 random(4);
  try {
    CalibrateTipAxis(Turn(truth, 35.0, 120.0, 80, 0.1, random),
                     Turn(truth, 5.0, 360.0, 160, 0.1, random));
    FAIL() << "a third of a turn was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("first turn: arc"), std::string::npos) << error.what();
  }
}

TEST(TipAxisCalibrationTest, OneCircleOnlyIsRefused) {
  const TrueAxis truth;
  std::mt19937 random(5);
  try {
    CalibrateTipAxis(Turn(truth, 20.0, 360.0, 160, 0.1, random),
                     Turn(truth, 20.0, 360.0, 160, 0.1, random));
    FAIL() << "the same circle twice was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("circle centres"), std::string::npos) << error.what();
  }
  EXPECT_THROW(CalibrateTipAxis(Turn(truth, 20.0, 360.0, 160, 0.1, random), {}), InputError);
}

TEST(TipAxisCalibrationTest, CollinearPointsAreRefused) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(i, 2.0 * i, 0.5 * i);
  EXPECT_THROW(FitCircle3(line, "line"), InputError);
}

}  // namespace
}  // namespace emtrust
