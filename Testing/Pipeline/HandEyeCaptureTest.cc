// Guided hand-eye capture from live streams: the real simulator's calibration session as
// `emtrust devices` serves it, and synthetic hands that hold still, never do, or keep to one axis.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>

#include "../Cli/CommandRun.h"
#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "Pipeline/HandEyeCapture.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/SimulatorFeed.h"
#include "Pipeline/SyntheticHand.h"
#include "Simulation/World/TrueCalibration.h"
#include "Support/AllocationCounter.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::SimulatorFeed;
using testing::SyntheticHand;

double TranslationError_mm(const Rigid3& a, const Rigid3& b) {
  return (a.translation() - b.translation()).norm();
}
double RotationError_deg(const Rigid3& a, const Rigid3& b) {
  return DegFromRad(RotationAngle(Eigen::Matrix3d(a.linear().transpose() * b.linear())));
}

// One sample's loop noise (eq. 1) from the paper's stated figures: both optical bodies and the
// EM sensor. X and Y are fitted to every sample of 24 stations; three times this noise over
// √24 bounds their error while leaving room for the lever arms that turn rotation noise into
// translation (each station averages some 20 samples, which the bound does not count).
const double kSampleNoise_mm = std::sqrt(2.0 * 0.4 * 0.4 + 1.4 * 1.4);
const double kSampleNoise_deg = std::sqrt(2.0 * 0.12 * 0.12 + 0.5 * 0.5);
const double kBound_mm = 3.0 * kSampleNoise_mm / std::sqrt(24.0);    // 0.92 mm
const double kBound_deg = 3.0 * kSampleNoise_deg / std::sqrt(24.0);  // 0.32°

// The simulator's hand-eye session (24 poses held 0.5 s, 1 s moves, seed 3), one loop and the
// start of the next, captured with the options of its true calibration file (the devices' time
// offsets) and solved once for the tests that look at it. The scenario draws its orientations at
// random within 60°, and this seed's two closest are 3.6° apart: with the default 10° some
// holds would add no station, so this capture takes every station at least 2° from the others.
constexpr std::uint64_t kSeed = 3;

class SimulatorCapture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    feed_ = new SimulatorFeed("handeye-calibration", kSeed);
    HandEyeCaptureOptions options = CaptureOptionsFor(feed_->TrueCalibrationFile());
    options.minStationAngle_deg = 2.0;
    capture_ = new HandEyeCapture(options);
    feed_->SendUntil(feed_->duration_s() + 0.7,
                     [](const TransformMessage& m) { capture_->OnTransform(m); });
    result_ = new HandEyeCaptureResult(capture_->Solve());
  }
  static void TearDownTestSuite() {
    delete result_;
    delete capture_;
    delete feed_;
  }

  static SimulatorFeed* feed_;
  static HandEyeCapture* capture_;
  static HandEyeCaptureResult* result_;
};
SimulatorFeed* SimulatorCapture::feed_ = nullptr;
HandEyeCapture* SimulatorCapture::capture_ = nullptr;
HandEyeCaptureResult* SimulatorCapture::result_ = nullptr;

TEST_F(SimulatorCapture, TakesOneStationPerHeldPose) {
  const HandEyeCaptureStatus status = capture_->status();
  EXPECT_EQ(status.stations, 24);
  // The scenario starts over at its first pose, which is no new station.
  EXPECT_EQ(status.rejectedHolds, 1u);
  EXPECT_EQ(status.hint, "enough stations: solve");
  EXPECT_EQ(status.progress, 1.0);
  EXPECT_EQ(status.ignoredPoses, 0u);
  EXPECT_GT(status.axisSpread_deg, 3.0 * status.minAxisSpread_deg);
  // Each station averages a 0.5 s hold's EM samples at 40 Hz, and is taken as its hold ends
  // (hold i from 1.5 i to 1.5 i + 0.5 s), or a little before when the eased end of the move
  // into it was already within the still limits.
  const std::vector<CapturedStation> stations = capture_->stations();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    EXPECT_NEAR(double(stations[i].samples.size()), 20.5, 1.5) << i;
    const double taken_s = stations[i].time_s - SimulatorFeed::kEpoch_s;
    EXPECT_GT(taken_s, 1.5 * i + 0.35) << i;
    EXPECT_LT(taken_s, 1.5 * i + 0.55) << i;
  }
  EXPECT_THAT(Describe(stations[0], 1), ::testing::MatchesRegex("1: [0-9]+ samples"));
  EXPECT_THAT(Describe(stations[1], 2),
              ::testing::MatchesRegex("2: [0-9]+ samples, [0-9]+\\.[0-9]° from the nearest"));
}

TEST_F(SimulatorCapture, SolveRecoversTheTrueCalibrationWithinTheNoise) {
  const EMTrustCalibration truth = world::TrueCalibration(feed_->worldConfig(), 0.01);
  const HandEyeResult& solved = result_->handEye;
  EXPECT_EQ(result_->stations, 24);
  EXPECT_THAT(Describe(*result_),
              ::testing::MatchesRegex("24 stations \\([0-9]+ samples\\): residual "
                                      "RMS 1\\.[0-9]{3} mm, 0\\.[0-9]{3}°; "
                                      "distrust threshold [0-9.]+"));
  EXPECT_LT(TranslationError_mm(solved.shaftToShaftBody, *truth.shaftToShaftBody), kBound_mm);
  EXPECT_LT(RotationError_deg(solved.shaftToShaftBody, *truth.shaftToShaftBody), kBound_deg);
  EXPECT_LT(TranslationError_mm(solved.emTrackerToEmBody, *truth.emTrackerToEmBody), kBound_mm);
  EXPECT_LT(RotationError_deg(solved.emTrackerToEmBody, *truth.emTrackerToEmBody), kBound_deg);
  // Single samples' residuals, as the online detector sees them: the loop's noise, and a
  // threshold near the one pure noise exceeds in 1 % of the samples.
  EXPECT_NEAR(solved.residualRms_mm, kSampleNoise_mm, 0.3 * kSampleNoise_mm);
  EXPECT_GT(solved.distrustThreshold, 0.8 * *truth.distrustThreshold);
  EXPECT_LT(solved.distrustThreshold, 1.6 * *truth.distrustThreshold);
}

TEST_F(SimulatorCapture, AgreesWithTheCommandOnTheSimulatorsRecordingOfTheSameSession) {
  const fs::path folder =
      fs::path(::testing::TempDir()) / ("emtrust_capture_" + std::to_string(getpid()));
  fs::create_directories(folder);
  const std::string recording = (folder / "handeye.igs.mha").string();
  const std::string calibration = (folder / "calibration.xml").string();
  int exitCode = -1;
  const std::string simulated =
      testing::RunEmtrust("simulate --scenario handeye-calibration --seed " +
                              std::to_string(kSeed) + " --no-images --output " + recording,
                          &exitCode);
  ASSERT_EQ(exitCode, 0) << simulated;
  const std::string calibrated =
      testing::RunEmtrust("calibrate handeye " + recording + " --output " + calibration, &exitCode);
  ASSERT_EQ(exitCode, 0) << calibrated;
  const EMTrustCalibration command = ReadCalibration(PlusConfiguration::Load(calibration));
  fs::remove_all(folder);

  // The same measurements, less the first and last sample or so of some holds: the two
  // solutions are far closer to each other than either is to the truth.
  const HandEyeResult& solved = result_->handEye;
  EXPECT_LT(TranslationError_mm(solved.shaftToShaftBody, *command.shaftToShaftBody), kBound_mm / 5);
  EXPECT_LT(RotationError_deg(solved.shaftToShaftBody, *command.shaftToShaftBody), kBound_deg / 5);
  EXPECT_LT(TranslationError_mm(solved.emTrackerToEmBody, *command.emTrackerToEmBody),
            kBound_mm / 5);
  EXPECT_LT(RotationError_deg(solved.emTrackerToEmBody, *command.emTrackerToEmBody),
            kBound_deg / 5);
  EXPECT_NEAR(solved.distrustThreshold, *command.distrustThreshold,
              0.15 * *command.distrustThreshold);
  EXPECT_NEAR(solved.residualRms_mm, *command.shaftToShaftBodyError_mm, 0.05);
}

TEST(HandEyeCapture, TheDefaultMinimumAngleRefusesTheSessionsNearRepeats) {
  SimulatorFeed feed("handeye-calibration", kSeed);
  HandEyeCapture capture(CaptureOptionsFor(feed.TrueCalibrationFile()));
  feed.SendUntil(feed.duration_s(), [&](const TransformMessage& m) { capture.OnTransform(m); });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_EQ(status.stations + int(status.rejectedHolds), 24);
  EXPECT_GE(status.stations, 12);
  for (const CapturedStation& station : capture.stations()) {
    if (station.nearestAngle_deg != 0.0) {
      EXPECT_GE(station.nearestAngle_deg, 10.0);
    }
  }
}

// Synthetic hands: the paper's noise at 60 Hz optical and 40 Hz EM.
std::vector<SyntheticHand::Hold> DistinctHolds(SyntheticHand& hand, int count, double hold_s) {
  std::vector<SyntheticHand::Hold> holds;
  while (int(holds.size()) < count) {
    const Rigid3 pose = hand.setup.RandomShaftToEmTracker(hand.random, RadFromDeg(60.0));
    const bool distinct = std::all_of(holds.begin(), holds.end(), [&](const auto& h) {
      return RotationError_deg(h.shaftToEmTracker, pose) > 20.0;
    });
    if (distinct) holds.push_back({pose, hold_s});
  }
  return holds;
}

// Turning at 20°/s about an axis that itself turns, and drifting at 10 mm/s.
Rigid3 Wandering(const Rigid3& start, double time_s) {
  const Eigen::Vector3d axis =
      Eigen::Vector3d(std::cos(0.3 * time_s), std::sin(0.3 * time_s), 0.5).normalized();
  Rigid3 pose = start;
  pose.linear() = start.linear() * Eigen::AngleAxisd(RadFromDeg(20.0) * time_s, axis).matrix();
  pose.translation() += Eigen::Vector3d(10.0, 0.0, 0.0) * std::sin(time_s);
  return pose;
}

TEST(HandEyeCapture, AStreamThatNeverHoldsStillGivesNoStation) {
  SyntheticHand hand(11);
  HandEyeCapture capture;
  const Rigid3 start = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  double longestHeld_s = 0.0;
  hand.Follow([&](double t) { return Wandering(start, t); }, 0.0, 20.0,
              [&](const TransformMessage& m) {
                capture.OnTransform(m);
                longestHeld_s = std::max(longestHeld_s, capture.status().held_s);
              });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_EQ(status.stations, 0);
  EXPECT_EQ(status.rejectedHolds, 0u);
  EXPECT_EQ(status.emSamples, 800u);
  EXPECT_LT(longestHeld_s, 0.5 * status.hold_s);
  EXPECT_EQ(status.hint, "hold still in a new orientation");
  EXPECT_THROW(capture.Solve(), InputError);
}

TEST(HandEyeCapture, NearlyIdenticalHoldsGiveOneStation) {
  SyntheticHand hand(12);
  HandEyeCapture capture;
  const Rigid3 held = hand.setup.RandomShaftToEmTracker(hand.random, RadFromDeg(30.0));
  Rigid3 nearby = held;
  nearby.linear() = held.linear() * Eigen::AngleAxisd(RadFromDeg(4.0), Eigen::Vector3d::UnitY());
  nearby.translation() += Eigen::Vector3d(0.0, 8.0, 0.0);
  // Held 3 s, nudged by 4°, held again, back, held again.
  hand.Play({{held, 3.0}, {nearby, 1.0}, {held, 1.0}}, 0.6, 0.0,
            [&](const TransformMessage& m) { capture.OnTransform(m); });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_EQ(status.stations, 1);
  EXPECT_EQ(status.rejectedHolds, 2u);
  EXPECT_THAT(status.hint, HasSubstr("of station 1: turn the transducer further"));
  EXPECT_TRUE(status.holding);
  EXPECT_EQ(status.progress, 1.0 / 12.0);
}

TEST(HandEyeCapture, StationsAboutOneAxisAreRefusedWithTheReason) {
  SyntheticHand hand(13);
  HandEyeCapture capture;
  const Rigid3 start = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  std::vector<SyntheticHand::Hold> holds;
  for (int i = 0; i < 6; ++i) {
    Rigid3 turned = start;
    turned.linear() =
        start.linear() * Eigen::AngleAxisd(RadFromDeg(15.0 * i), Eigen::Vector3d::UnitZ()).matrix();
    holds.push_back({turned, 0.8});
  }
  hand.Play(holds, 0.7, 0.0, [&](const TransformMessage& m) { capture.OnTransform(m); });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_EQ(status.stations, 6);
  EXPECT_LT(status.axisSpread_deg, status.minAxisSpread_deg);
  EXPECT_THAT(status.hint, HasSubstr("turn the transducer about another axis"));
  try {
    capture.Solve();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("hand-eye capture: "));
    EXPECT_THAT(error.what(), HasSubstr("rotate the transducer about different axes"));
  }
}

TEST(HandEyeCapture, TooFewStationsAreRefusedAndClearStartsOver) {
  SyntheticHand hand(14);
  HandEyeCapture capture;
  hand.Play(DistinctHolds(hand, 2, 0.8), 0.7, 0.0,
            [&](const TransformMessage& m) { capture.OnTransform(m); });
  ASSERT_EQ(capture.status().stations, 2);
  try {
    capture.Solve();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("stations: expected at least 3"));
  }
  capture.Clear();
  EXPECT_EQ(capture.status().stations, 0);
  EXPECT_TRUE(capture.stations().empty());
}

TEST(HandEyeCapture, NonRigidAndNaNPosesAreIgnoredAndCounted) {
  SyntheticHand hand(15);
  HandEyeCapture capture;
  std::uint64_t sent = 0, spoiled = 0;
  hand.Play(DistinctHolds(hand, 4, 0.8), 0.7, 0.0, [&](const TransformMessage& m) {
    TransformMessage copy = m;
    if (++sent % 25 == 0) {
      copy.transform.matrix()(0, 0) = std::nan("");
      ++spoiled;
    } else if (sent % 25 == 12) {
      copy.transform.matrix().topLeftCorner<3, 3>() *= 1.1;  // scaled: not rigid
      ++spoiled;
    }
    capture.OnTransform(copy);
  });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_EQ(status.ignoredPoses, spoiled);
  EXPECT_GT(spoiled, 20u);
  EXPECT_EQ(status.stations, 4);
}

TEST(HandEyeCapture, AStalledOpticalBodyEndsTheHoldAndSaysWhich) {
  SyntheticHand hand(16);
  HandEyeCapture capture;
  const Rigid3 held = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  hand.Follow([&](double) { return held; }, 0.0, 0.3,
              [&](const TransformMessage& m) { capture.OnTransform(m); });
  EXPECT_TRUE(capture.status().holding);
  // The shaft body hidden: its messages stop (SendValidTransformsOnly).
  hand.Follow([&](double) { return held; }, 0.3, 1.0,
              [&](const TransformMessage& m) {
                if (m.deviceName != names::kShaftBodyToTracker) capture.OnTransform(m);
              });
  const HandEyeCaptureStatus status = capture.status();
  EXPECT_FALSE(status.holding);
  EXPECT_EQ(status.stations, 0);
  EXPECT_THAT(status.hint, HasSubstr("ShaftBodyToTracker not seen"));
}

TEST(HandEyeCapture, AnEmSilenceEndsTheHoldAndWhatFollowsIsJudgedAnew) {
  SyntheticHand hand(18);
  HandEyeCapture capture;
  const Rigid3 held = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  const auto hold = [&](double from_s, double to_s, bool em) {
    hand.Follow([&](double) { return held; }, from_s, to_s,
                [&](const TransformMessage& m) {
                  if (em || m.deviceName != names::kShaftToEmTracker) capture.OnTransform(m);
                });
  };
  hold(0.0, 1.0, true);
  ASSERT_EQ(capture.status().stations, 1);
  hold(1.0, 1.4, false);  // longer than maxSampleGap_s
  hold(1.4, 2.4, true);
  // The same orientation held again: a new hold, refused as no new station.
  EXPECT_EQ(capture.status().stations, 1);
  EXPECT_EQ(capture.status().rejectedHolds, 1u);
}

TEST(HandEyeCapture, StatusIsReadWhileTheTrackingThreadFeeds) {
  SimulatorFeed feed("handeye-calibration", 5);
  HandEyeCapture capture(CaptureOptionsFor(feed.TrueCalibrationFile()));
  std::vector<TransformMessage> messages;
  feed.SendUntil(10.0, [&](const TransformMessage& m) { messages.push_back(m); });
  std::atomic<bool> reading{false}, done{false};
  std::thread tracking([&] {
    while (!reading) std::this_thread::yield();
    for (const TransformMessage& m : messages) capture.OnTransform(m);
    done = true;
  });
  int lastStations = 0, reads = 0;
  do {
    const HandEyeCaptureStatus status = capture.status();
    reading = true;
    EXPECT_GE(status.stations, lastStations);
    lastStations = status.stations;
    EXPECT_LE(capture.stations().size(), 7u);
    ++reads;
  } while (!done);
  tracking.join();
  EXPECT_GT(reads, 1);
  EXPECT_GE(capture.status().stations, 5);  // 7 holds in 10 s, some closer than 10°
}

TEST(HandEyeCapture, MessagesAllocateNothingOnceWarm) {
  SyntheticHand hand(17);
  const Rigid3 start = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  std::vector<TransformMessage> messages;
  hand.Follow([&](double t) { return Wandering(start, t); }, 0.0, 12.0,
              [&](const TransformMessage& m) { messages.push_back(m); });
  HandEyeCapture capture;
  const std::size_t warm = messages.size() / 6;  // two seconds
  for (std::size_t i = 0; i < warm; ++i) capture.OnTransform(messages[i]);
  const std::size_t before = testing::AllocationCount();
  for (std::size_t i = warm; i < messages.size(); ++i) capture.OnTransform(messages[i]);
  EXPECT_EQ(testing::AllocationCount(), before);
}

}  // namespace
}  // namespace emtrust
