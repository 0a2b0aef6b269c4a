#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "Pipeline/RecordingDetector.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSequence.h"

namespace emtrust {
namespace {

using testing::Random;
using testing::SyntheticSetup;

struct Collected {
  std::vector<FrameDetection> detections;
  std::vector<SampleResult> samples;  // copies: a detection's pointers die with the call
  std::vector<std::string> warnings;
};

Collected Detect(const SyntheticSetup& setup, const Sequence& recording) {
  DistrustSettings settings;
  settings.shaftToShaftBody = setup.shaftToShaftBody;
  settings.emTrackerToEmBody = setup.emTrackerToEmBody;
  settings.threshold = 6.0;
  settings.redundancyMethod = RedundancyMethod::kRigid;
  Collected collected;
  RecordingDetector detector(settings, "rec.igs.mha");
  detector.Run(
      recording,
      [&](const FrameDetection& detection) {
        collected.detections.push_back(detection);
        collected.samples.push_back(detection.sample);
      },
      [&](const std::string& warning) { collected.warnings.push_back(warning); });
  return collected;
}

TEST(RecordingDetectorTest, FlagsTheDistortedSegmentsOfAFreehandRecording) {
  Random random(80);
  SyntheticSetup setup = SyntheticSetup::Make(random);
  const std::vector<testing::SyntheticFrame> frames =
      testing::MakeFreehandFrames(setup, random, 30, 40);
  const Collected collected = Detect(setup, testing::ToSequence(frames));
  ASSERT_EQ(collected.samples.size(), frames.size());
  int flaggedStatic = 0, staticFrames = 0, unknown = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SampleResult& sample = collected.samples[i];
    unknown += sample.state == TrustState::kUnknown;
    if (frames[i].distortion != "static") continue;
    ++staticFrames;
    flaggedStatic += sample.state == TrustState::kDistorted;
  }
  EXPECT_EQ(unknown, 40);  // the shaft body out of view for 0.5 s every 15 s
  EXPECT_GT(flaggedStatic, staticFrames / 2);
  EXPECT_TRUE(collected.warnings.empty());
}

TEST(RecordingDetectorTest, NonRigidMatricesAreTakenAsInvalidAndReported) {
  Random random(81);
  SyntheticSetup setup = SyntheticSetup::Make(random);
  Sequence recording = testing::ToSequence(testing::MakeCalibrationFrames(setup, random, 3, 1.0));
  FindTransform(recording.frame(1), "ShaftToEmTracker")->matrix(0, 0) = 3.0;
  FindTransform(recording.frame(2), "ShaftBodyToTracker")->matrix.topLeftCorner<3, 3>() *= 1.1;
  const Collected collected = Detect(setup, recording);
  ASSERT_EQ(collected.samples.size(), 3u);
  EXPECT_EQ(collected.samples[0].state, TrustState::kOk);
  EXPECT_EQ(collected.samples[1].state, TrustState::kUnknown);
  EXPECT_STREQ(collected.samples[1].reason, "ShaftToEmTracker is INVALID");
  EXPECT_EQ(collected.samples[2].state, TrustState::kUnknown);
  EXPECT_STREQ(collected.samples[2].reason, "ShaftBodyToTracker is INVALID");
  ASSERT_EQ(collected.warnings.size(), 2u);
  EXPECT_EQ(collected.warnings[0].rfind("rec.igs.mha: frame 1: ShaftToEmTrackerTransform: expected "
                                        "a rigid transform",
                                        0),
            0u)
      << collected.warnings[0];
}

TEST(RecordingDetectorTest, OutOfOrderFramesAreSkippedAndReported) {
  Random random(83);
  SyntheticSetup setup = SyntheticSetup::Make(random);
  Sequence recording = testing::ToSequence(testing::MakeCalibrationFrames(setup, random, 4, 1.0));
  recording.frame(2).timestamp_s = recording.frame(1).timestamp_s;  // a repeated stamp
  const Collected collected = Detect(setup, recording);
  ASSERT_EQ(collected.detections.size(), 3u);
  EXPECT_EQ(collected.detections[2].frameIndex, 3u);
  EXPECT_EQ(collected.samples[2].state, TrustState::kOk);
  ASSERT_EQ(collected.warnings.size(), 1u);
  EXPECT_EQ(
      collected.warnings[0].rfind("rec.igs.mha: frame 2: Timestamp: expected a time after", 0), 0u)
      << collected.warnings[0];
}

TEST(RecordingDetectorTest, FramesWithoutTheShaftSensorGiveNoRow) {
  Random random(82);
  SyntheticSetup setup = SyntheticSetup::Make(random);
  Sequence recording = testing::ToSequence(testing::MakeCalibrationFrames(setup, random, 4, 1.0));
  std::vector<SequenceTransform>& transforms = recording.frame(2).transforms;
  transforms.erase(transforms.begin() + 2);  // ShaftToEmTracker
  const Collected collected = Detect(setup, recording);
  ASSERT_EQ(collected.detections.size(), 3u);
  EXPECT_EQ(collected.detections[2].frameIndex, 3u);
}

}  // namespace
}  // namespace emtrust
