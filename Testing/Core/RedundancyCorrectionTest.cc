#include <gtest/gtest.h>

#include "Core/Tracking/RedundancyCorrection.h"
#include "Support/PoseMatchers.h"
#include "Support/RandomPoses.h"

namespace emtrust {
namespace {

using testing::PosesNear;
using testing::Random;

struct Scene {
  Rigid3 shaftTrue;
  Rigid3 tipTrue;
};

Scene MakeScene(Random& random) {
  Scene scene;
  scene.shaftTrue = testing::RandomPose(random, 300.0);
  Rigid3 tipToShaft = Rigid3::Identity();
  tipToShaft.linear() = testing::RandomRotationUpTo(random, RadFromDeg(60.0));
  tipToShaft.translation() = Eigen::Vector3d(2.0, -3.0, 40.0);  // tip 40 mm ahead of the shaft
  scene.tipTrue = scene.shaftTrue * tipToShaft;
  return scene;
}

TEST(RedundancyCorrectionTest, UndistortedInputIsReturnedUnchanged) {
  Random random(20);
  const Scene s = MakeScene(random);
  for (RedundancyMethod method : {RedundancyMethod::kPaper, RedundancyMethod::kRigid}) {
    EXPECT_TRUE(PosesNear(CorrectTipByRedundancy(s.shaftTrue, s.shaftTrue, s.tipTrue, method),
                          s.tipTrue, 1e-9, 1e-12));
  }
}

TEST(RedundancyCorrectionTest, BothAreExactForACommonTranslationError) {
  Random random(21);
  const Scene s = MakeScene(random);
  Rigid3 shift = Rigid3::Identity();
  shift.translation() = Eigen::Vector3d(4.0, -7.0, 2.5);
  for (RedundancyMethod method : {RedundancyMethod::kPaper, RedundancyMethod::kRigid}) {
    EXPECT_TRUE(PosesNear(
        CorrectTipByRedundancy(s.shaftTrue, shift * s.shaftTrue, shift * s.tipTrue, method),
        s.tipTrue, 1e-9, 1e-12));
  }
}

TEST(RedundancyCorrectionTest, RigidVariantIsExactForARigidDistortionAndThePaperIsNot) {
  Random random(22);
  const Scene s = MakeScene(random);
  // Both sensors see the same rigid distortion: a 3° turn about a point near them plus a shift.
  const Eigen::Vector3d pivot = s.shaftTrue.translation() + Eigen::Vector3d(5, 5, 5);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(RadFromDeg(3.0), Eigen::Vector3d(0.3, -0.5, 0.8).normalized())
          .toRotationMatrix();
  Rigid3 distortion = Rigid3::Identity();
  distortion.linear() = turn;
  distortion.translation() = pivot - turn * pivot + Eigen::Vector3d(1.0, 0.5, -2.0);

  const Rigid3 shaftMeasured = distortion * s.shaftTrue;
  const Rigid3 tipMeasured = distortion * s.tipTrue;
  const Rigid3 rigid =
      CorrectTipByRedundancy(s.shaftTrue, shaftMeasured, tipMeasured, RedundancyMethod::kRigid);
  EXPECT_TRUE(PosesNear(rigid, s.tipTrue, 1e-9, 1e-12));

  const Rigid3 paper =
      CorrectTipByRedundancy(s.shaftTrue, shaftMeasured, tipMeasured, RedundancyMethod::kPaper);
  const double paperError_mm = testing::TranslationDistance_mm(paper, s.tipTrue);
  // The paper's translation ignores the lever arm: its error is the turn applied to the tip's
  // offset from the shaft sensor, ≈ 40 mm · 3° in radians ≈ 2.1 mm.
  const Eigen::Vector3d lever = s.tipTrue.translation() - s.shaftTrue.translation();
  EXPECT_NEAR(paperError_mm, ((turn - Eigen::Matrix3d::Identity()) * lever).norm(), 1e-9);
  EXPECT_GT(paperError_mm, 1.5);
}

TEST(RedundancyCorrectionTest, PaperFormulaIsAsPrinted) {
  Random random(23);
  const Rigid3 calib = testing::RandomPose(random, 100.0);
  const Rigid3 meas = testing::RandomPose(random, 100.0);
  const Rigid3 tip = testing::RandomPose(random, 100.0);
  const Rigid3 result = CorrectTipByRedundancy(calib, meas, tip, RedundancyMethod::kPaper);
  const Eigen::Matrix3d expectedRotation =
      meas.linear().transpose() * calib.linear() * tip.linear();  // eq. 3
  const Eigen::Vector3d expectedTranslation =
      -meas.translation() + calib.translation() + tip.translation();  // eq. 4, second form
  EXPECT_LT((result.linear() - expectedRotation).norm(), 1e-12);
  EXPECT_LT((result.translation() - expectedTranslation).norm(), 1e-12);
}

TEST(RedundancyCorrectionTest, MethodNamesRoundTrip) {
  RedundancyMethod method = RedundancyMethod::kPaper;
  EXPECT_TRUE(ParseRedundancyMethod("Rigid", &method));
  EXPECT_EQ(method, RedundancyMethod::kRigid);
  EXPECT_STREQ(ToString(method), "Rigid");
  EXPECT_TRUE(ParseRedundancyMethod(ToString(RedundancyMethod::kPaper), &method));
  EXPECT_EQ(method, RedundancyMethod::kPaper);
  EXPECT_FALSE(ParseRedundancyMethod("rigid", &method));
}

}  // namespace
}  // namespace emtrust
