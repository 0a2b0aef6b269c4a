#include <gtest/gtest.h>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Pipeline/UltrasoundFrames.h"
#include "SyntheticBScan.h"

namespace emtrust {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// As a file of them would be read: frame by frame.
SequenceStream Streamed(const Sequence& sequence, const char* name) {
  return SequenceStream::FromBytes(FormatSequence(sequence, SequenceFormat::kMetaImage), name);
}

SequenceStream BScans(const std::vector<double>& times_s) {
  ImageGeometry geometry;
  geometry.width = kWidth;
  geometry.height = kHeight;
  Sequence scans(geometry);
  testing::BScanSpec spec;
  spec.width = kWidth;
  spec.height = kHeight;
  spec.depthAtCentre_px = 120.0;
  const std::vector<std::uint8_t> pixels = testing::MakeBScan(spec);
  for (double t : times_s) {
    SequenceFrame frame;
    frame.timestamp_s = t;
    frame.imageStatus = ImageStatus::kOk;
    scans.AddFrame(std::move(frame), pixels.data());
  }
  return Streamed(scans, "scans");
}

// Tracker poses at 0 and 1 s, 10 mm and 0.2 rad apart, and an invalid one at 2 s.
Sequence TrackerBuffer() {
  Sequence tracker;
  for (int k = 0; k < 3; ++k) {
    SequenceFrame frame;
    frame.timestamp_s = k;
    Rigid3 pose = Rigid3::Identity();
    pose.linear() = Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d::UnitZ()).matrix();
    pose.translation() = Eigen::Vector3d(10.0 * k, 0, 0);
    frame.transforms.push_back({"ProbeToTracker", pose.matrix(),
                                k < 2 ? TransformStatus::kOk : TransformStatus::kInvalid});
    tracker.AddFrame(std::move(frame));
  }
  return tracker;
}

TEST(UltrasoundFrames, InterpolatesPosesFromASeparateTrackerBuffer) {
  const Sequence tracker = TrackerBuffer();
  SequenceStream scans = BScans({0.15, 0.5, 1.5, 2.0});
  // 0.15 s + 0.1 s offset = 0.25 s; 1.6 and 2.1 s lie nearest the invalid pose at 2 s.
  const UltrasoundFrames frames =
      UltrasoundFramesOf(scans, "scans", {&tracker, "tracker", 0.1, 2.0}, "ProbeToTracker");
  ASSERT_EQ(frames.wall.size(), 2u);
  EXPECT_EQ(frames.withoutPose, 2);
  EXPECT_NEAR(frames.wall[0].tipToReference.translation().x(), 2.5, 1e-12);
  EXPECT_NEAR(RotationAngle(frames.wall[0].tipToReference.linear()), 0.05, 1e-12);
  EXPECT_NEAR(frames.wall[1].tipToReference.translation().x(), 6.0, 1e-12);
  // The line's ends at its outermost inliers, on the reflector.
  EXPECT_LT(frames.wall[0].first_px.x(), 10.0);
  EXPECT_GT(frames.wall[0].last_px.x(), kWidth - 14.0);
  EXPECT_NEAR(frames.wall[0].first_px.y(), 120.0, 1.0);  // a level reflector
}

TEST(UltrasoundFrames, PoseGapsWiderThanTheLimitAreNotBridged) {
  const Sequence tracker = TrackerBuffer();
  SequenceStream scans = BScans({0.5});  // 0.5 s from either pose, which are 1 s apart
  const UltrasoundFrames frames =
      UltrasoundFramesOf(scans, "scans", {&tracker, "tracker", 0.0, 0.4}, "ProbeToTracker");
  EXPECT_TRUE(frames.wall.empty());
  EXPECT_EQ(frames.withoutPose, 1);
}

TEST(UltrasoundFrames, RefusesTrackerOnlyRecordingsAndUnknownTransforms) {
  const Sequence tracker = TrackerBuffer();
  SequenceStream trackerOnly = Streamed(tracker, "tracker");
  EXPECT_THROW(UltrasoundFramesOf(trackerOnly, "tracker", "ProbeToTracker", "TargetToTracker"),
               InputError);
  SequenceStream scans = BScans({0.5});
  EXPECT_THROW(
      UltrasoundFramesOf(scans, "scans", {&tracker, "tracker", 0.0, 2.0}, "NeedleToTracker"),
      InputError);
}

}  // namespace
}  // namespace emtrust
