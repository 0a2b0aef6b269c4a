#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Core/Geometry/InputError.h"
#include "Core/Temporal/TemporalCalibration.h"

namespace emtrust {
namespace {

// A smooth random hand motion: a few seeded sinusoids between 0.15 and 1.2 Hz along a slanted
// axis, with a smaller sway across it.
class HandMotion {
 public:
  explicit HandMotion(unsigned seed, double amplitude_mm = 10.0) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> frequency(0.15, 1.2), phase(0.0, 6.283);
    for (int i = 0; i < 5; ++i) {
      waves_.push_back({frequency(random), phase(random), amplitude_mm / (1.0 + i)});
    }
  }
  Eigen::Vector3d At(double t) const {
    double along = 0.0, across = 0.0;
    for (const Wave& w : waves_) {
      along += w.amplitude * std::sin(2.0 * 3.14159265358979 * w.frequency * t + w.phase);
      across += 0.1 * w.amplitude * std::cos(3.1 * w.frequency * t + w.phase);
    }
    return along * Eigen::Vector3d(0.6, 0.0, 0.8) + across * Eigen::Vector3d(0.0, 1.0, 0.0);
  }

 private:
  struct Wave {
    double frequency, phase, amplitude;
  };
  std::vector<Wave> waves_;
};

// Samples the motion at `rate_hz` with timestamp jitter and position noise; the stream stamps
// each sample `lag_s` late (it shows the motion of lag_s earlier).
MotionSignal Sample(const HandMotion& motion, double rate_hz, double lag_s, unsigned seed,
                    double start_s = 100.0, double duration_s = 30.0) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.003, 0.003);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (double t = start_s; t < start_s + duration_s; t += 1.0 / rate_hz) {
    const double stamp = t + jitter(random);
    times.push_back(stamp);
    positions.push_back(motion.At(stamp - lag_s) +
                        Eigen::Vector3d(noise(random), noise(random), noise(random)));
  }
  return PrincipalAxisSignal(times, positions);
}

TEST(TemporalCalibrationTest, RecoversAKnownLagBetweenStreamsOfDifferentRates) {
  const HandMotion motion(1);
  const MotionSignal fixed = Sample(motion, 40.0, 0.0, 2);
  const MotionSignal moving = Sample(motion, 30.0, 0.137, 3);
  const TemporalCalibrationResult result = CalibrateTemporal(fixed, moving);
  EXPECT_NEAR(result.movingLag_s, 0.137, 0.002);
  EXPECT_GT(result.correlation, 0.99);
  EXPECT_LT(result.rmsDifference, 0.15);
  EXPECT_TRUE(result.reliable) << result.warning;
  EXPECT_EQ(result.fixedSamples, static_cast<int>(fixed.time_s.size()));
}

TEST(TemporalCalibrationTest, AMovingStreamThatLeadsHasANegativeLag) {
  const HandMotion motion(4);
  const TemporalCalibrationResult result =
      CalibrateTemporal(Sample(motion, 40.0, 0.0, 5), Sample(motion, 30.0, -0.061, 6));
  EXPECT_NEAR(result.movingLag_s, -0.061, 0.002);
}

TEST(TemporalCalibrationTest, AFlippedAxisIsMatchedWithTheOtherSign) {
  const HandMotion motion(7);
  MotionSignal moving = Sample(motion, 30.0, 0.137, 8);
  for (double& v : moving.value) v = -v;  // e.g. image depth grows as the probe is raised
  const TemporalCalibrationResult result = CalibrateTemporal(Sample(motion, 40.0, 0.0, 9), moving);
  EXPECT_NEAR(result.movingLag_s, 0.137, 0.002);
  EXPECT_TRUE(result.signFlipped);
  EXPECT_GT(result.correlation, 0.99);
}

TEST(TemporalCalibrationTest, RefusesAStreamThatHardlyMoves) {
  const MotionSignal still = Sample(HandMotion(10, 0.05), 30.0, 0.0, 11);
  try {
    CalibrateTemporal(Sample(HandMotion(10), 40.0, 0.0, 12), still);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("moving stream: motion"), std::string::npos)
        << error.what();
  }
}

TEST(TemporalCalibrationTest, RefusesTooFewSamplesAndStreamsThatDoNotOverlap) {
  const HandMotion motion(13);
  MotionSignal shortStream = Sample(motion, 30.0, 0.0, 14, 100.0, 0.5);
  EXPECT_THROW(CalibrateTemporal(Sample(motion, 40.0, 0.0, 15), shortStream), InputError);
  const MotionSignal later = Sample(motion, 30.0, 0.0, 16, 200.0);
  EXPECT_THROW(CalibrateTemporal(Sample(motion, 40.0, 0.0, 17), later), InputError);
}

TEST(TemporalCalibrationTest, ALagBeyondTheRangeIsReportedAsUnreliable) {
  const HandMotion motion(18);
  const TemporalCalibrationResult result =
      CalibrateTemporal(Sample(motion, 40.0, 0.0, 19), Sample(motion, 30.0, 0.8, 20));
  EXPECT_FALSE(result.reliable);
  EXPECT_NE(result.warning.find("edge of the search range"), std::string::npos) << result.warning;
  TemporalCalibrationOptions wide;
  wide.maxLag_s = 1.5;
  EXPECT_NEAR(CalibrateTemporal(Sample(motion, 40.0, 0.0, 19), Sample(motion, 30.0, 0.8, 20), wide)
                  .movingLag_s,
              0.8, 0.002);
}

TEST(TemporalCalibrationTest, PrincipalAxisFollowsTheDominantMotion) {
  const HandMotion motion(21);
  std::vector<Eigen::Vector3d> positions;
  for (int i = 0; i < 400; ++i) positions.push_back(motion.At(0.05 * i));
  const Eigen::Vector3d axis = PrincipalAxis(positions);
  EXPECT_NEAR(std::abs(axis.dot(Eigen::Vector3d(0.6, 0.0, 0.8))), 1.0, 0.01);
}

}  // namespace
}  // namespace emtrust
