// The online pipeline fed with synthetic streams on a stepped clock: states, selected tip,
// time offsets, staleness, the overlay and the vision seam.
#include <gtest/gtest.h>

#include "Pipeline/OnlineRig.h"
#include "Support/PoseMatchers.h"

namespace emtrust {
namespace {

using testing::OnlineRig;
using testing::PosesNear;
using testing::SceneRecord;

constexpr double kSample_s = 0.004;  // 250 Hz

// Feeds tracker samples from `from_s` for `duration_s`, each received at its own time.
void Feed(OnlinePipeline& pipeline, const OnlineRig& rig, double from_s, double duration_s) {
  for (double t = from_s; t < from_s + duration_s - 1e-9; t += kSample_s) {
    for (const Message& m : rig.TrackingSample(t)) pipeline.OnMessage(m, t);
    pipeline.Tick(t);
  }
}

int CountColour(const SceneRecord::Image& image, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  int count = 0;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    count += image.pixels[i] == r && image.pixels[i + 1] == g && image.pixels[i + 2] == b;
  }
  return count;
}

const std::uint8_t* PixelAt(const SceneRecord::Image& image, double x, double y) {
  const int xi = static_cast<int>(std::lround(x));
  const int yi = static_cast<int>(std::lround(y));
  return image.pixels.data() + 3 * (static_cast<std::size_t>(yi) * image.header.width + xi);
}

TEST(OnlinePipeline, OkSamplesShowTheRawTipAndLeaveTheVisionPoseUnpublished) {
  OnlineRig rig;
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.2);
  EXPECT_EQ(pipeline.evaluatedSamples(), 50u);
  ASSERT_EQ(scene.states.size(), 50u);
  EXPECT_EQ(scene.states.back().state, TrustState::kOk) << scene.states.back().reason;
  EXPECT_LT(scene.scalars.at("Distrust"), 1e-6);
  const double last_s = 49 * kSample_s;
  EXPECT_TRUE(
      PosesNear(scene.transforms.at("TipToTracker"), rig.TrueTipToTracker(last_s), 1e-6, 1e-9));
  EXPECT_TRUE(PosesNear(scene.transforms.at("ImageToTracker"),
                        scene.transforms.at("TipToTracker") * rig.settings.imageToTip->imageToTip,
                        1e-9, 1e-12));
  EXPECT_EQ(scene.transforms.count("TipVisionToTracker"), 0u);
}

TEST(OnlinePipeline, DistortedSamplesShowTheTipCorrectedByRedundancy) {
  OnlineRig rig;
  rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.1);
  EXPECT_EQ(scene.states.back().state, TrustState::kDistorted);
  EXPECT_NEAR(scene.scalars.at("DistrustTranslation_mm"), 5.0, 1e-6);
  const Rigid3 trueTip = rig.TrueTipToTracker(24 * kSample_s);
  EXPECT_TRUE(PosesNear(scene.transforms.at("TipRedundToTracker"), trueTip, 1e-6, 1e-9));
  EXPECT_GT(testing::TranslationDistance_mm(scene.transforms.at("TipToTracker"), trueTip), 4.0);
  EXPECT_TRUE(PosesNear(scene.transforms.at("ImageToTracker"),
                        trueTip * rig.settings.imageToTip->imageToTip, 1e-6, 1e-9));
}

// With a bending model (a hinge at the rig's tip sensor, straight at its mount), a field error
// both sensors share moves the raw tip where no bending reaches, while the redundancy-corrected
// tip fits the model: the fused tip is the true one, shown, and the sample CORRECTED.
TEST(OnlinePipeline, WithABendingModelAFlaggedSampleShowsTheFusedTipAndIsCorrected) {
  OnlineRig rig;
  rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  rig.settings.tip = rig.HingeAtTheTip();
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.1);
  EXPECT_EQ(scene.states.back().state, TrustState::kCorrected) << scene.states.back().reason;
  EXPECT_NEAR(scene.scalars.at("TipDistrust_mm"), 5.0, 1e-6);
  const Rigid3 trueTip = rig.TrueTipToTracker(24 * kSample_s);
  EXPECT_TRUE(PosesNear(scene.transforms.at("TipFusedToTracker"), trueTip, 1e-6, 1e-9));
  EXPECT_EQ(scene.transforms.count("TipModelToTracker"), 1u);
  EXPECT_TRUE(PosesNear(scene.transforms.at("ImageToTracker"),
                        trueTip * rig.settings.imageToTip->imageToTip, 1e-6, 1e-9));
}

TEST(OnlinePipeline, TheEmDevicesTimeOffsetAlignsItWithTheOpticalPoses) {
  OnlineRig rig;
  rig.emLatency_s = 0.03;  // 3 mm of motion at 100 mm/s: far above the 1 mm threshold
  {
    SceneRecord scene;
    OnlinePipeline pipeline(rig.settings, &scene);
    Feed(pipeline, rig, 0.0, 0.2);
    EXPECT_EQ(scene.states.back().state, TrustState::kDistorted);
  }
  rig.settings.emTimeOffset_s = -0.03;
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.2);
  EXPECT_EQ(scene.states.back().state, TrustState::kOk) << scene.states.back().reason;
  EXPECT_LT(scene.scalars.at("Distrust"), 1e-3);
}

TEST(OnlinePipeline, SilenceBeyondTheLimitIsUnknownEveryTenthOfASecondUntilDataReturns) {
  OnlineRig rig;
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.4);
  const double last_s = 0.4 - kSample_s;
  const std::size_t before = scene.states.size();
  for (double now = last_s + 0.01; now <= last_s + 0.245; now += 0.01) pipeline.Tick(now);
  EXPECT_EQ(scene.states.size(), before) << "no report while within the 0.25 s limit";
  std::vector<double> reports;
  for (double now = last_s + 0.255; now < last_s + 1.0; now += 0.01) {
    pipeline.Tick(now);
    if (scene.states.size() > before + reports.size()) reports.push_back(now);
  }
  ASSERT_GE(reports.size(), 7u);
  EXPECT_LT(reports.front() - last_s, 0.26);
  for (std::size_t i = 1; i < reports.size(); ++i) EXPECT_LE(reports[i] - reports[i - 1], 0.111);
  EXPECT_EQ(scene.states.back().state, TrustState::kUnknown);
  EXPECT_NE(scene.states.back().reason.find("silent"), std::string::npos)
      << scene.states.back().reason;
  Feed(pipeline, rig, last_s + 1.0, 0.02);
  EXPECT_EQ(scene.states.back().state, TrustState::kOk) << scene.states.back().reason;
}

TEST(OnlinePipeline, AnOpticalBodyGoneSilentMakesTheEmSamplesUnknown) {
  OnlineRig rig;
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  Feed(pipeline, rig, 0.0, 0.1);
  for (double t = 0.1; t < 0.5; t += kSample_s) {
    for (const Message& m : rig.TrackingSample(t)) {
      if (DeviceName(m) != "EmBodyToTracker") pipeline.OnMessage(m, t);
    }
    pipeline.Tick(t);
  }
  EXPECT_EQ(scene.states.back().state, TrustState::kUnknown);
  EXPECT_NE(scene.states.back().reason.find("EmBodyToTracker"), std::string::npos);
}

TEST(OnlinePipeline, NothingReceivedIsUnknownFromTheFirstTick) {
  OnlineRig rig;
  SceneRecord scene;
  OnlinePipeline pipeline(rig.settings, &scene);
  pipeline.Tick(100.0);
  ASSERT_EQ(scene.states.size(), 1u);
  EXPECT_EQ(scene.states[0].state, TrustState::kUnknown);
  EXPECT_EQ(scene.states[0].reason, "ShaftToEmTracker not received yet");
}

class OverlayTest : public ::testing::Test {
 protected:
  // Tracking up to `until_s`, a white B-scan, a dark frame; returns the Overlay image.
  const SceneRecord::Image& Render(double until_s, double frameAt_s) {
    pipeline_ = std::make_unique<OnlinePipeline>(rig_.settings, &scene_);
    Feed(*pipeline_, rig_, 0.0, until_s);
    pipeline_->OnMessage(rig_.BScan(until_s - kSample_s), until_s);
    pipeline_->OnMessage(rig_.VideoFrame(until_s - kSample_s), frameAt_s);
    return scene_.images.at("Overlay");
  }
  // Where the B-scan's pixel (u, v) must appear: through the camera model, distortion included.
  PixelPoint Expected(double u_px, double v_px) const {
    const Eigen::Vector3d p = rig_.imageToCamera * Eigen::Vector3d(0.4 * u_px, 0.4 * v_px, 0.0);
    return *rig_.settings.camera->Project(p.x(), p.y(), p.z());
  }

  OnlineRig rig_;
  SceneRecord scene_;
  std::unique_ptr<OnlinePipeline> pipeline_;
};

TEST_F(OverlayTest, TheBScanIsBlendedWhereTheCameraSeesItAndOutlinedGreenWhenOk) {
  const SceneRecord::Image& overlay = Render(0.2, 0.2);
  const PixelPoint centre = Expected(49.5, 39.5);
  const std::uint8_t blended = static_cast<std::uint8_t>((40 * 102 + 255 * 154) >> 8);
  EXPECT_EQ(PixelAt(overlay, centre.x_px, centre.y_px)[0], blended);
  EXPECT_EQ(PixelAt(overlay, 5, 5)[0], 40) << "outside the B-scan the frame is untouched";
  const PixelPoint corner = Expected(0, 0);
  const std::uint8_t* c = PixelAt(overlay, corner.x_px, corner.y_px);
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[1], 200);
  EXPECT_GT(CountColour(overlay, 0, 200, 0), 400);
  EXPECT_EQ(CountColour(overlay, 230, 0, 0), 0);
}

// The oblique telescope turned by 0.5 rad from its calibration pose: the B-scan is drawn where the
// turned camera sees it, and a pipeline that kept the calibrated camera would miss it.
TEST_F(OverlayTest, TheCameraFollowsTheTelescopesTurn) {
  Rigid3 telescopeAtCalibration = Rigid3::Identity();
  telescopeAtCalibration.translation() = Eigen::Vector3d(0.0, 30.0, 60.0);
  rig_.settings.telescopeToLapBody = telescopeAtCalibration;
  rig_.telescopeTurn.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).matrix();
  rig_.telescopeTurn.translation() =
      Eigen::Vector3d(0, -40, 0) - rig_.telescopeTurn.linear() * Eigen::Vector3d(0, -40, 0);
  const PixelPoint centre = Expected(49.5, 39.5);
  const std::uint8_t blended = static_cast<std::uint8_t>((40 * 102 + 255 * 154) >> 8);
  EXPECT_EQ(PixelAt(Render(0.2, 0.2), centre.x_px, centre.y_px)[0], blended);

  OnlineSettings withoutTelescope = rig_.settings;
  withoutTelescope.telescopeToLapBody.reset();
  SceneRecord scene;
  OnlinePipeline pipeline(withoutTelescope, &scene);
  Feed(pipeline, rig_, 0.0, 0.2);
  pipeline.OnMessage(rig_.BScan(0.2 - kSample_s), 0.2);
  pipeline.OnMessage(rig_.VideoFrame(0.2 - kSample_s), 0.2);
  EXPECT_EQ(PixelAt(scene.images.at("Overlay"), centre.x_px, centre.y_px)[0], 40);
}

TEST_F(OverlayTest, LensDistortionBendsTheEdgesAsTheCameraModelDoes) {
  // The top edge 30 mm above the optical axis at 60 mm, where the barrel distortion shows.
  rig_.imageToCamera.translation() = Eigen::Vector3d(-20.0, -30.0, 60.0);
  const SceneRecord::Image& overlay = Render(0.2, 0.2);
  // The middle of the top edge, projected with distortion, is outline; the straight chord
  // between the corners (where a pinhole warp would put it) is not.
  const PixelPoint middle = Expected(49.5, 0);
  EXPECT_EQ(PixelAt(overlay, middle.x_px, middle.y_px)[1], 200);
  const PixelPoint left = Expected(0, 0);
  const PixelPoint right = Expected(99, 0);
  const double chordY = 0.5 * (left.y_px + right.y_px);
  ASSERT_GT(std::abs(chordY - middle.y_px), 3.0) << "the test needs visible distortion";
}

TEST_F(OverlayTest, DistortedIsRedAndStaleIsGreyDashed) {
  rig_.emError.translation() = Eigen::Vector3d(0.0, 0.0, 3.0);
  EXPECT_GT(CountColour(Render(0.2, 0.2), 230, 0, 0), 400);
  SceneRecord::Image stale = Render(0.2, 0.2 + 0.3);
  const int grey = CountColour(stale, 160, 160, 160);
  EXPECT_GT(grey, 200);
  EXPECT_EQ(CountColour(stale, 230, 0, 0), 0);
}

// The shaft body hidden (a hand in the line of sight): no distrust, so UNKNOWN, but the B-scan
// is still drawn where the raw EM tip puts it, grey and dashed — shown, not verified.
TEST_F(OverlayTest, WithTheShaftBodyHiddenTheBScanIsDrawnByTheRawTipGreyDashed) {
  pipeline_ = std::make_unique<OnlinePipeline>(rig_.settings, &scene_);
  Feed(*pipeline_, rig_, 0.0, 0.1);
  for (double t = 0.1; t < 0.2; t += kSample_s) {
    for (const Message& m : rig_.TrackingSample(t)) {
      if (DeviceName(m) != "ShaftBodyToTracker") pipeline_->OnMessage(m, t);
    }
  }
  pipeline_->OnMessage(rig_.BScan(0.2 - kSample_s), 0.2);
  pipeline_->OnMessage(rig_.VideoFrame(0.2 - kSample_s), 0.2);
  EXPECT_EQ(scene_.states.back().state, TrustState::kUnknown);
  const SceneRecord::Image& overlay = scene_.images.at("Overlay");
  const PixelPoint centre = Expected(49.5, 39.5);
  const std::uint8_t blended = static_cast<std::uint8_t>((40 * 102 + 255 * 154) >> 8);
  EXPECT_EQ(PixelAt(overlay, centre.x_px, centre.y_px)[0], blended);
  EXPECT_GT(CountColour(overlay, 160, 160, 160), 200);
  EXPECT_EQ(CountColour(overlay, 0, 200, 0), 0);
}

TEST_F(OverlayTest, TheVisionHookYieldsTipVisionToTrackerAndAYellowCorrectedOutline) {
  rig_.emError.translation() = Eigen::Vector3d(0.0, 0.0, 3.0);
  const Rigid3 visionTip = rig_.TrueTipToTracker(0.2 - kSample_s);
  int calls = 0;
  rig_.settings.overlay.alpha = 0.5;
  pipeline_ = std::make_unique<OnlinePipeline>(rig_.settings, &scene_);
  pipeline_->SetVisionCorrection([&](const VisionFrame& frame) -> std::optional<Rigid3> {
    ++calls;
    EXPECT_EQ(frame.latest->state, TrustState::kDistorted);
    return visionTip;
  });
  Feed(*pipeline_, rig_, 0.0, 0.2);
  pipeline_->OnMessage(rig_.BScan(0.2 - kSample_s), 0.2);
  pipeline_->OnMessage(rig_.VideoFrame(0.2 - kSample_s), 0.2);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(PosesNear(scene_.transforms.at("TipVisionToTracker"), visionTip, 1e-12, 1e-12));
  EXPECT_EQ(scene_.states.back().state, TrustState::kCorrected);
  EXPECT_GT(CountColour(scene_.images.at("Overlay"), 255, 220, 0), 400);
}

TEST_F(OverlayTest, TheUltrasoundImageCarriesImageToTrackerAtItsOwnTime) {
  Render(0.2, 0.2);
  const SceneRecord::Image& us = scene_.images.at("Ultrasound");
  EXPECT_EQ(us.header.width, 100);
  EXPECT_DOUBLE_EQ(us.header.spacing_mm.x(), 0.4);
  EXPECT_TRUE(PosesNear(
      us.header.imageToTracker,
      rig_.TrueTipToTracker(0.2 - kSample_s) * rig_.settings.imageToTip->imageToTip, 1e-6, 1e-9));
}

}  // namespace
}  // namespace emtrust
