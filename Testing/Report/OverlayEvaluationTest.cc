// Table 3 over frames (OverlayEvaluation): each estimate of the tip carried to the reference
// marker by TipToTipBody⁻¹ and measured against it, against a synthetic camera where the answer
// is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "Report/OverlayEvaluation.h"

namespace emtrust {
namespace {

// A pinhole camera (no lens distortion) at the Tracker origin looking along +z.
CameraModel Pinhole() { return CameraModel(720, 576, 600.0, 600.0, 359.5, 287.5, {}); }

Rigid3 Translation(double x, double y, double z) {
  Rigid3 pose = Rigid3::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

class OverlayEvaluationTest : public ::testing::Test {
 protected:
  OverlayEvaluationTest()
      : tipToTipBody_(MakeRigid(
            Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
            Eigen::Vector3d(10.0, 30.0, -15.0))),
        evaluation_(Pinhole(), tipToTipBody_) {}

  // A frame whose marker sits on the optical axis at `depth_mm`, the tip where TipToTipBody puts
  // it; each estimate of the tip moved by `offset` (Tracker mm).
  OverlayFrameInput Frame(double depth_mm, const Eigen::Vector3d& emOffset_mm, bool distorted) {
    OverlayFrameInput input;
    input.tipBodyToTracker =
        MakeRigid(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 0.0, depth_mm));
    const Rigid3 tipToTracker = input.tipBodyToTracker * tipToTipBody_;
    input.tipToTracker =
        Translation(emOffset_mm.x(), emOffset_mm.y(), emOffset_mm.z()) * tipToTracker;
    input.tipRedundToTracker = Translation(0.5 * emOffset_mm.x(), 0.0, 0.0) * tipToTracker;
    vision_ = tipToTracker;
    input.distorted = distorted;
    return input;
  }

  Rigid3 tipToTipBody_;
  Rigid3 vision_ = Rigid3::Identity();
  OverlayEvaluation evaluation_;
};

TEST_F(OverlayEvaluationTest, EachEstimateIsCarriedToTheMarkerAndMeasuredInTheImagePlane) {
  // On the axis, a lateral offset of e mm in the plane through the marker is e mm (eq. 10–11).
  OverlayFrameInput input = Frame(100.0, Eigen::Vector3d(3.0, 0.0, 0.0), false);
  input.tipVisionToTracker = &vision_;
  evaluation_.Add(input);
  evaluation_.Add(Frame(150.0, Eigen::Vector3d(0.0, 4.0, 0.0), true));
  const OverlayErrorTable& table = evaluation_.table();
  EXPECT_NEAR(table.At(0, 0).mean_mm(), 0.0, 1e-9);  // the optical marker is the reference
  EXPECT_NEAR(table.At(0, 1).mean_mm(), 3.0, 1e-9);
  EXPECT_NEAR(table.At(0, 2).mean_mm(), 1.5, 1e-9);
  EXPECT_NEAR(table.At(0, 3).mean_mm(), 0.0, 1e-9);
  EXPECT_NEAR(table.At(1, 1).mean_mm(), 4.0, 1e-9);
  EXPECT_NEAR(table.At(1, 2).mean_mm(), 0.0, 1e-9);
  // No vision correction in the distorted frame: its row has no sample, the others have one.
  EXPECT_EQ(table.At(1, 3).samples(), 0);
  EXPECT_EQ(table.At(1, 1).samples(), 1);
  EXPECT_EQ(evaluation_.projected(), 2);  // no image given: the optical marker projected
  EXPECT_EQ(evaluation_.segmented(), 0);
}

TEST_F(OverlayEvaluationTest, FramesOutsideFiveToTwentyCentimetresAreLeftOut) {
  evaluation_.Add(Frame(40.0, Eigen::Vector3d(3.0, 0.0, 0.0), false));
  evaluation_.Add(Frame(250.0, Eigen::Vector3d(3.0, 0.0, 0.0), false));
  evaluation_.Add(Frame(-100.0, Eigen::Vector3d(3.0, 0.0, 0.0), false));
  EXPECT_EQ(evaluation_.rejected(), 3);
  EXPECT_EQ(evaluation_.table().At(0, 1).samples(), 0);
}

}  // namespace
}  // namespace emtrust
