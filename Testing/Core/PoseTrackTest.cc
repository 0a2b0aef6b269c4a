#include <gtest/gtest.h>

#include "Core/Tracking/PoseTrack.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;

Rigid3 PoseAt(double time_s) {
  // A smooth motion: constant velocity and a constant turn rate about a fixed axis, so that
  // SLERP + linear interpolation between samples reproduces it exactly.
  Rigid3 pose = Rigid3::Identity();
  pose.linear() =
      Eigen::AngleAxisd(0.8 * time_s, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(10.0 * time_s, -5.0 * time_s, 2.0);
  return pose;
}

TEST(PoseTrackTest, InterpolatesBetweenSamplesExactlyForUniformMotion) {
  PoseTrack track(64);
  for (int i = 0; i < 10; ++i) track.Add(i / 60.0, PoseAt(i / 60.0), TransformStatus::kOk);
  for (double t : {0.0, 0.01, 0.0833, 0.1, 0.149}) {
    const AlignedPose aligned = track.At(t, 0.05);
    ASSERT_TRUE(aligned.ok()) << t;
    EXPECT_TRUE(PosesNear(aligned.pose, PoseAt(t), 1e-12, 1e-12)) << t;
  }
}

TEST(PoseTrackTest, AppliesTheDeviceTimeOffsetAsPlusDoes) {
  PoseTrack track(64, /*timeOffset_s=*/-0.02);  // device stamps run 20 ms late
  for (int i = 0; i < 10; ++i) track.Add(0.02 + i / 60.0, PoseAt(i / 60.0), TransformStatus::kOk);
  const AlignedPose aligned = track.At(0.05, 0.05);
  ASSERT_TRUE(aligned.ok());
  EXPECT_TRUE(PosesNear(aligned.pose, PoseAt(0.05), 1e-12, 1e-12));
}

TEST(PoseTrackTest, NeverExtrapolatesBeyondTheGap) {
  PoseTrack track(64);
  track.Add(0.0, PoseAt(0.0), TransformStatus::kOk);
  track.Add(0.1, PoseAt(0.1), TransformStatus::kOk);
  EXPECT_EQ(track.At(0.13, 0.05).status, AlignStatus::kOk);  // holds the last within the gap
  EXPECT_TRUE(PosesNear(track.At(0.13, 0.05).pose, PoseAt(0.1), 1e-12, 1e-12));
  EXPECT_EQ(track.At(0.16, 0.05).status, AlignStatus::kStale);
  EXPECT_NEAR(track.At(0.16, 0.05).gap_s, 0.06, 1e-12);
  EXPECT_EQ(track.At(-0.2, 0.05).status, AlignStatus::kStale);
  // Between two samples 0.1 s apart with a 0.05 s limit: only near either end.
  EXPECT_EQ(track.At(0.05, 0.04).status, AlignStatus::kStale);
  EXPECT_TRUE(PosesNear(track.At(0.02, 0.04).pose, PoseAt(0.0), 1e-12, 1e-12));
}

TEST(PoseTrackTest, ReportsTheNearestInvalidSample) {
  PoseTrack track(64);
  track.Add(0.0, PoseAt(0.0), TransformStatus::kOk);
  track.Add(0.1, PoseAt(0.1), TransformStatus::kOutOfView);
  track.Add(0.2, PoseAt(0.2), TransformStatus::kOk);
  const AlignedPose aligned = track.At(0.11, 0.2);
  EXPECT_EQ(aligned.status, AlignStatus::kInvalid);
  EXPECT_EQ(aligned.sampleStatus, TransformStatus::kOutOfView);
  EXPECT_EQ(track.At(0.19, 0.2).status, AlignStatus::kOk);  // the valid sample is nearer
  EXPECT_TRUE(PosesNear(track.At(0.19, 0.2).pose, PoseAt(0.2), 1e-12, 1e-12));
}

TEST(PoseTrackTest, RejectsOutOfOrderAndNonFiniteTimestampsKeepingTheHistory) {
  PoseTrack track(64);
  EXPECT_EQ(track.At(0.0, 1.0).status, AlignStatus::kNoData);
  EXPECT_TRUE(track.Add(1.0, PoseAt(1.0), TransformStatus::kOk));
  EXPECT_FALSE(track.Add(0.5, PoseAt(0.5), TransformStatus::kOk));
  EXPECT_FALSE(track.Add(1.0, PoseAt(1.0), TransformStatus::kOk));
  EXPECT_FALSE(track.Add(std::nan(""), PoseAt(1.0), TransformStatus::kOk));
  EXPECT_EQ(track.size(), 1u);
  EXPECT_EQ(track.rejectedOutOfOrder(), 3u);
  EXPECT_TRUE(track.Add(1.1, PoseAt(1.1), TransformStatus::kOk));
}

TEST(PoseTrackTest, RingKeepsTheNewestSamples) {
  PoseTrack track(4);
  for (int i = 0; i < 10; ++i) track.Add(i * 0.1, PoseAt(i * 0.1), TransformStatus::kOk);
  EXPECT_EQ(track.size(), 4u);
  EXPECT_NEAR(track.newestTime_s(), 0.9, 1e-12);
  EXPECT_EQ(track.At(0.35, 0.01).status, AlignStatus::kStale);  // dropped from the ring
  EXPECT_TRUE(PosesNear(track.At(0.65, 0.1).pose, PoseAt(0.65), 1e-12, 1e-12));
}

}  // namespace
}  // namespace emtrust
