#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "Core/Calibration/HandEyeClosedForm.h"
#include "Core/Geometry/InputError.h"
#include "HandEyeTestStations.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

using ::testing::HasSubstr;
using testing::PosesNear;
using testing::Random;
using testing::SyntheticSetup;

void ExpectNoiseFreeRecovery(double maxRotation_rad) {
  for (int seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 10, maxRotation_rad, true);
    const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations);
    EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9)) << seed;
    EXPECT_TRUE(PosesNear(solution.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9)) << seed;
  }
}

TEST(HandEyeClosedFormTest, NoiseFreeSmallRotationsRecoverXAndY) {
  ExpectNoiseFreeRecovery(RadFromDeg(30.0));
}

TEST(HandEyeClosedFormTest, NoiseFreeFullRangeRecoversXAndY) { ExpectNoiseFreeRecovery(kPi); }

TEST(HandEyeClosedFormTest, LongRecordingsPairAnEvenlySpacedSubsetOfStations) {
  Random random(3);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 2400, kPi, true);  // a minute at 40 Hz
  DaniilidisOptions options;
  options.maxStationsForMotions = 50;
  const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations, options);
  const AxEqualsXbSolution& motions = solution.axEqualsXb;
  EXPECT_EQ(
      motions.motionsUsed + motions.motionsDroppedNearZero + motions.motionsDroppedNearHalfTurn,
      50 * 49 / 2);
  EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9));
  EXPECT_TRUE(PosesNear(solution.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9));
}

TEST(HandEyeClosedFormTest, MotionsNearAHalfTurnAreDroppedAndCounted) {
  for (double halfTurn_deg : {176.0, 179.9, 180.0}) {
    Random random(21);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = testing::StationsWithHalfTurns(random, setup, 8, 4, halfTurn_deg);
    const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations);
    EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9))
        << halfTurn_deg;
    EXPECT_TRUE(PosesNear(solution.emTrackerToEmBody, setup.emTrackerToEmBody, 1e-9, 1e-9))
        << halfTurn_deg;
    EXPECT_GE(solution.axEqualsXb.motionsDroppedNearHalfTurn, 4) << halfTurn_deg;
    EXPECT_EQ(solution.axEqualsXb.motionsUsed + solution.axEqualsXb.motionsDroppedNearHalfTurn +
                  solution.axEqualsXb.motionsDroppedNearZero,
              8 * 7 / 2);
  }
}

TEST(HandEyeClosedFormTest, NoiseFreeMotionsJustInsideTheHalfTurnThresholdAreUsed) {
  // 174° motions are kept; their scalar parts are far enough from zero (0.05) for the sign.
  Random random(22);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = testing::StationsWithHalfTurns(random, setup, 8, 4, 174.0);
  const HandEyeClosedForm solution = SolveHandEyeClosedForm(stations);
  EXPECT_TRUE(PosesNear(solution.shaftToShaftBody, setup.shaftToShaftBody, 1e-9, 1e-9));
}

TEST(HandEyeClosedFormTest, ThresholdsAreConfigurableAndEveryMotionIsCounted) {
  Random random(23);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 12, RadFromDeg(30.0), true);
  DaniilidisOptions options;
  options.minMotionAngle_deg = 25.0;
  options.maxMotionAngle_deg = 45.0;
  const AxEqualsXbSolution solution = SolveAxEqualsXbDaniilidis(StationMotions(stations), options);
  EXPECT_GT(solution.motionsDroppedNearZero, 0);
  EXPECT_GT(solution.motionsDroppedNearHalfTurn, 0);
  EXPECT_EQ(
      solution.motionsUsed + solution.motionsDroppedNearZero + solution.motionsDroppedNearHalfTurn,
      12 * 11 / 2);
  EXPECT_TRUE(PosesNear(solution.x, setup.shaftToShaftBody, 1e-9, 1e-9));
}

TEST(HandEyeClosedFormTest, EitherQuaternionSignGivesTheSameX) {
  Random random(24);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto motions = StationMotions(setup.Stations(random, 15, kPi, false));
  std::vector<HandEyeMotion> flipped = motions;
  std::bernoulli_distribution flip(0.5);
  for (HandEyeMotion& m : flipped) {
    if (flip(random)) m.a = -m.a;
    if (flip(random)) m.b = -m.b;
  }
  EXPECT_TRUE(PosesNear(SolveAxEqualsXbDaniilidis(flipped).x, SolveAxEqualsXbDaniilidis(motions).x,
                        1e-12, 1e-12));
}

TEST(HandEyeClosedFormTest, MotionOrderAndDirectionDoNotMatter) {
  Random random(25);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto motions = StationMotions(setup.Stations(random, 15, kPi, false));
  std::vector<HandEyeMotion> reordered = motions;
  std::shuffle(reordered.begin(), reordered.end(), random);
  // The reverse motion (j to i instead of i to j) has the inverse dual quaternions.
  for (std::size_t k = 0; k < reordered.size(); k += 2) {
    reordered[k] = {DualQuaternion::FromRigid(reordered[k].a.ToRigid().inverse()),
                    DualQuaternion::FromRigid(reordered[k].b.ToRigid().inverse())};
  }
  EXPECT_TRUE(PosesNear(SolveAxEqualsXbDaniilidis(reordered).x,
                        SolveAxEqualsXbDaniilidis(motions).x, 1e-9, 1e-12));
}

TEST(HandEyeClosedFormTest, TranslationUnitsDoNotChangeTheRotation) {
  // Scaling all translations (mm to m) scales X's translation and leaves its rotation: the
  // normalisation makes the solve independent of the translation unit.
  Random random(26);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  auto stations = setup.Stations(random, 15, RadFromDeg(60.0), false);
  const Rigid3 inMillimetres = SolveHandEyeClosedForm(stations).shaftToShaftBody;
  for (HandEyeStation& s : stations) {
    for (Rigid3* pose : {&s.shaftBodyToTracker, &s.emBodyToTracker, &s.shaftToEmTracker}) {
      pose->translation() /= 1000.0;
    }
  }
  Rigid3 inMetres = SolveHandEyeClosedForm(stations).shaftToShaftBody;
  inMetres.translation() *= 1000.0;
  EXPECT_TRUE(PosesNear(inMetres, inMillimetres, 1e-9, 1e-12));
}

TEST(HandEyeClosedFormTest, ParallelAxesAreAnError) {
  for (bool noiseFree : {true, false}) {
    Random random(27);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = testing::StationsAboutOneAxis(random, setup, 10, noiseFree);
    try {
      SolveHandEyeClosedForm(stations);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(),
                  HasSubstr("motion axes: expected rotation axes spread by at least"));
    }
  }
}

TEST(HandEyeClosedFormTest, StationAxisSpreadIsTheSpreadTheClosedFormJudges) {
  Random random(29);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto spread = setup.Stations(random, 12, RadFromDeg(60.0), false);
  EXPECT_DOUBLE_EQ(StationAxisSpread_deg(spread),
                   SolveHandEyeClosedForm(spread).axEqualsXb.axisSpread_deg);
  EXPECT_GT(StationAxisSpread_deg(spread), 20.0);
  const auto oneAxis = testing::StationsAboutOneAxis(random, setup, 10, true);
  EXPECT_LT(StationAxisSpread_deg(oneAxis), 1e-6);
  const std::vector<HandEyeStation> one(1, spread.front());
  EXPECT_EQ(StationAxisSpread_deg(one), 0.0);
}

TEST(HandEyeClosedFormTest, TooFewUsableMotionsAreAnError) {
  Random random(28);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const Rigid3 pose = setup.RandomShaftToEmTracker(random, kPi);
  const std::vector<HandEyeStation> still(4, setup.TrueStation(pose));
  try {
    SolveHandEyeClosedForm(still);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("got 0 (6 dropped near 0°, 0 near 180°)"));
  }
}

TEST(HandEyeClosedFormTest, YGivenTheTrueXIsTheTrueY) {
  Random random(29);
  const SyntheticSetup setup = SyntheticSetup::Make(random);
  const auto stations = setup.Stations(random, 5, kPi, true);
  EXPECT_TRUE(PosesNear(SolveYGivenX(stations, setup.shaftToShaftBody), setup.emTrackerToEmBody,
                        1e-10, 1e-12));
}

}  // namespace
}  // namespace emtrust
