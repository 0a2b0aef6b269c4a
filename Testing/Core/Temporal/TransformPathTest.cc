#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

#include "Core/Geometry/InputError.h"
#include "Core/Temporal/TransformPath.h"

namespace emtrust {
namespace {

Eigen::Matrix4d Pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  pose.translation() = t;
  return pose.matrix();
}

class TransformPathTest : public ::testing::Test {
 protected:
  std::map<std::string, Eigen::Matrix4d> frame_{
      {"ProbeToTracker", Pose(0.3, {1, 2, 3}, {10, 20, 30})},
      {"ReferenceToTracker", Pose(-1.1, {0, 1, 1}, {-5, 7, 100})}};
  std::vector<std::string> names_{"ProbeToTracker", "ReferenceToTracker"};
  TransformLookup lookup_ = [this](const std::string& name) -> const Eigen::Matrix4d* {
    const auto it = frame_.find(name);
    return it == frame_.end() ? nullptr : &it->second;
  };
};

TEST_F(TransformPathTest, DirectTransformIsTakenAsStored) {
  const TransformPath path = FindTransformPath("ProbeToTracker", names_);
  ASSERT_EQ(path.steps.size(), 1u);
  EXPECT_FALSE(path.steps[0].inverted);
  EXPECT_TRUE(Evaluate(path, lookup_)->isApprox(frame_["ProbeToTracker"], 1e-12));
}

TEST_F(TransformPathTest, InverseIsComputed) {
  const TransformPath path = FindTransformPath("TrackerToReference", names_);
  ASSERT_EQ(path.steps.size(), 1u);
  EXPECT_TRUE(path.steps[0].inverted);
  const Eigen::Matrix4d product = *Evaluate(path, lookup_) * frame_["ReferenceToTracker"];
  EXPECT_TRUE(product.isApprox(Eigen::Matrix4d::Identity(), 1e-12));
}

TEST_F(TransformPathTest, ComposesThroughTheCommonFrameAsPlusServerDoes) {
  const TransformPath path = FindTransformPath("ProbeToReference", names_);
  EXPECT_EQ(path.Describe(), "ProbeToReference = inverse(ReferenceToTracker) * ProbeToTracker");
  const Eigen::Matrix4d expected =
      frame_["ReferenceToTracker"].inverse() * frame_["ProbeToTracker"];
  EXPECT_TRUE(Evaluate(path, lookup_)->isApprox(expected, 1e-12));
  // A point of the probe lands where the reference sees it.
  const Eigen::Vector4d probePoint(1, 2, 3, 1);
  const Eigen::Vector4d viaTracker =
      frame_["ReferenceToTracker"].inverse() * (frame_["ProbeToTracker"] * probePoint);
  EXPECT_TRUE((*Evaluate(path, lookup_) * probePoint).isApprox(viaTracker, 1e-12));
}

TEST_F(TransformPathTest, MissingTransformIsAClearError) {
  try {
    FindTransformPath("StylusToReference", names_);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("StylusToReference"), std::string::npos) << message;
    EXPECT_NE(message.find("stored: ProbeToTracker, ReferenceToTracker"), std::string::npos)
        << message;
  }
}

TEST_F(TransformPathTest, FrameWithoutANeededTransformGivesNothing) {
  const TransformPath path = FindTransformPath("ProbeToReference", names_);
  frame_.erase("ReferenceToTracker");
  EXPECT_FALSE(Evaluate(path, lookup_).has_value());
}

TEST_F(TransformPathTest, TwoCommonFramesAreAmbiguous) {
  const std::vector<std::string> names{"ProbeToTracker", "ReferenceToTracker", "ProbeToEm",
                                       "ReferenceToEm"};
  EXPECT_THROW(FindTransformPath("ProbeToReference", names), InputError);
}

}  // namespace
}  // namespace emtrust
