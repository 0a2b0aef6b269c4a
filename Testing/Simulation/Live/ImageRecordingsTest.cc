// `emtrust simulate`'s image recordings: all three files read back, frame counts follow the
// devices' rates, and the membrane the renderer draws is where its truth says.
#include <gtest/gtest.h>

#include <filesystem>

#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Simulation/Live/ImageRecordings.h"
#include "Simulation/World/TrackingSequence.h"
#include "Vision/ReflectorLine.h"

namespace emtrust::world {
namespace {

namespace fs = std::filesystem;

class ImageRecordings : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_images_" + std::to_string(getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Simulates `scenario` as `emtrust simulate` does, all three files.
  void Simulate(const std::string& scenario, double duration_s, std::uint64_t seed) {
    world_ = std::make_unique<World>(config_, MakeScenario(scenario, config_, seed, duration_s));
    record_ = SimulateTracking(*world_, seed);
    imaging_ = std::make_unique<WorldImaging>(*world_, seed);
    WriteSequence(Path(""), ToSequence(record_));
    if (ImagesOf(scenario).ultrasound) {
      WriteUltrasoundRecording(Path("Ultrasound"), *world_, *imaging_, record_, seed);
    }
    if (ImagesOf(scenario).laparoscope) {
      WriteLaparoscopeRecording(Path("Laparoscope"), *world_, *imaging_, record_, seed);
    }
  }
  std::string Path(const std::string& suffix) const {
    const std::string tracking = (folder_ / "rec.igs.mha").string();
    return suffix.empty() ? tracking : CompanionPath(tracking, suffix);
  }

  const WorldConfig config_ = DefaultWorldConfig();
  fs::path folder_;
  std::unique_ptr<World> world_;
  TrackingRecord record_;
  std::unique_ptr<WorldImaging> imaging_;
};

TEST_F(ImageRecordings, FreehandWritesThreeFilesAtTheDevicesRates) {
  Simulate("freehand", 2.0, 5);
  const Sequence tracking = ReadSequence(Path(""));
  const Sequence ultrasound = ReadSequence(Path("Ultrasound"));
  const Sequence video = ReadSequence(Path("Laparoscope"));
  EXPECT_EQ(tracking.frameCount(), 2u * 40u + 1u);
  EXPECT_EQ(ultrasound.frameCount(), 2u * 30u + 1u);
  EXPECT_EQ(video.frameCount(), 2u * 25u + 1u);
  EXPECT_EQ(ultrasound.geometry().width, 820u);
  EXPECT_EQ(ultrasound.geometry().height, 616u);
  EXPECT_EQ(ultrasound.geometry().components, 1u);
  EXPECT_EQ(video.geometry().width, 720u);
  EXPECT_EQ(video.geometry().height, 576u);
  EXPECT_EQ(video.geometry().components, 3u);
  for (const char* name : {"ShaftBodyToTracker", "EmBodyToTracker", "TipToEmTracker",
                           "ShaftToEmTracker", "TipTrueToTracker", "ImageToTip"}) {
    EXPECT_NE(FindTransform(ultrasound.frame(10), name), nullptr) << name;
  }
  for (const char* name : {"LapBodyToTracker", "TelescopeToTracker", "TipTrueToTracker"}) {
    EXPECT_NE(FindTransform(video.frame(10), name), nullptr) << name;
  }
  // The video shows more than tissue: the pixels of the first frame differ from a blank one.
  const std::uint8_t* pixels = video.FramePixels(0);
  EXPECT_NE(std::count(pixels, pixels + video.geometry().FrameBytes(), 0),
            std::ptrdiff_t(video.geometry().FrameBytes()));
}

// The true Image to EmTracker of a frame, from its truth.
Rigid3 ImageToEmTracker(const WorldConfig& config, const SequenceFrame& frame) {
  const Rigid3 tipToTracker(FindTransform(frame, "TipTrueToTracker")->matrix);
  return config.EmTrackerToTracker().inverse() * tipToTracker * config.ultrasound.imageToTipRigid;
}

TEST_F(ImageRecordings, UltrasoundCalibrationShowsTheMembraneWhereItsTruthSays) {
  Simulate("ultrasound-calibration", 12.0, 2);
  const Sequence ultrasound = ReadSequence(Path("Ultrasound"));
  EXPECT_FALSE(fs::exists(Path("Laparoscope")));
  const UltrasoundGeometry& us = config_.ultrasound;
  const BScanGeometry geometry{us.width_px, us.height_px, us.pixelSpacing_mm.x(),
                               us.pixelSpacing_mm.y()};
  const PhantomPlane membrane = imaging_->phantomInEmTracker().planes.at(0);
  int calibration = 0;
  int detected = 0;
  for (const SequenceFrame& frame : ultrasound.frames()) {
    ASSERT_NE(FindField(frame.fields, "Phase"), nullptr);
    ASSERT_NE(FindTransform(frame, "TargetToEmTracker"), nullptr);
    if (*FindField(frame.fields, "Phase") != "calibration") continue;
    ++calibration;
    const PlaneInImage truth = PlaneCrossing(geometry, membrane, ImageToEmTracker(config_, frame));
    ASSERT_TRUE(truth.visible);
    const double centre_px = 0.5 * (us.width_px - 1);
    EXPECT_GE(truth.DepthAt_px(centre_px), 0.25 * us.height_px);
    EXPECT_LE(truth.DepthAt_px(centre_px), 0.75 * us.height_px);
    EXPECT_LE(std::abs(std::atan(truth.slope * us.pixelSpacing_mm.y() / us.pixelSpacing_mm.x())),
              RadFromDeg(25.0));
    const std::size_t index = std::size_t(&frame - ultrasound.frames().data());
    std::string reason;
    const std::optional<ReflectorLine> line =
        DetectReflectorLine(ultrasound.FramePixels(index), us.width_px, us.height_px, us.width_px,
                            ReflectorLineOptions{}, &reason);
    if (!line) continue;
    ++detected;
    EXPECT_NEAR(line->depthAtCentre_px, truth.DepthAt_px(centre_px), 2.0) << index;
  }
  EXPECT_GT(calibration, 40);
  // Steep tilts weaken the echo (cos⁴ of the incidence); most poses must still show a line.
  EXPECT_GT(detected, calibration * 3 / 4);
}

TEST(UltrasoundCalibrationScenario, HoldsFortyDistinctPosesThenTwentyChecks) {
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario("ultrasound-calibration", config, 4));
  std::vector<Rigid3> poses;
  int checks = 0;
  for (double t = 0.25; t < world.duration_s(); t += 1.0) {
    const SceneState scene = world.Scene(t);
    ASSERT_TRUE(scene.recording) << t;
    if (std::string(scene.phase) == "check") ++checks;
    if (std::string(scene.phase) == "calibration") poses.push_back(scene.shaftToEmTracker);
  }
  EXPECT_EQ(poses.size(), 40u);
  EXPECT_EQ(checks, 20);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    EXPECT_GT((poses[i].translation() - poses[i - 1].translation()).norm() +
                  Eigen::AngleAxisd(poses[i].linear().transpose() * poses[i - 1].linear()).angle(),
              1.0);
  }
}

}  // namespace
}  // namespace emtrust::world
