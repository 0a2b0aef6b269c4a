// Recordings of the simulator: determinism, clocks, and reading them back with their truth.
#include <gtest/gtest.h>

#include <filesystem>

#include "IO/Config/PlusConfiguration.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Simulation/World/DeviceClock.h"
#include "Simulation/World/TrackingSequence.h"
#include "Simulation/World/TrueCalibration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust::world {
namespace {

std::string Recording(const std::string& scenario, std::uint64_t seed, double duration_s) {
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario(scenario, config, seed, duration_s));
  return FormatSequence(ToSequence(SimulateTracking(world, seed)), SequenceFormat::kMetaImage);
}

TEST(RecordingTest, SameSeedGivesTheSameBytes) {
  EXPECT_EQ(Recording("freehand", 7, 15.0), Recording("freehand", 7, 15.0));
  EXPECT_NE(Recording("freehand", 7, 15.0), Recording("freehand", 8, 15.0));
}

TEST(RecordingTest, ClocksShiftTimestampsByTheLatency) {
  StreamClock clock{40.0, 0.035, 0.0};
  Random jitter(1);
  for (const SampleTime& time : SampleTimes(clock, 2.0, jitter)) {
    EXPECT_NEAR(time.recorded_s - time.true_s, 0.035, 1e-12);
  }
  clock.jitter_s = 0.001;
  double sum_s = 0.0;
  const std::vector<SampleTime> times = SampleTimes(clock, 100.0, jitter);
  for (std::size_t i = 0; i < times.size(); ++i) {
    sum_s += times[i].recorded_s - times[i].true_s;
    if (i > 0) {
      EXPECT_GT(times[i].recorded_s, times[i - 1].recorded_s);
    }
  }
  // Mean of 4001 jittered latencies: 0.035 s within 4 standard errors (1 ms / √4001).
  EXPECT_NEAR(sum_s / double(times.size()), 0.035, 4 * 0.001 / std::sqrt(4001.0));
}

TEST(RecordingTest, ReadsBackWithItsGroundTruth) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "emtrust_world_recording.igs.mha").string();
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario("freehand", config, 3, 30.0));
  const TrackingRecord record = SimulateTracking(world, 3);
  WriteSequence(path, ToSequence(record));
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.frameCount(), record.em.size());
  int distorted = 0;
  int occluded = 0;
  for (std::size_t i = 0; i < sequence.frameCount(); ++i) {
    const SequenceFrame& frame = sequence.frame(i);
    const EmSample& em = record.em[i];
    EXPECT_EQ(frame.timestamp_s, em.time_s);
    const SequenceTransform* truth = FindTransform(frame, "TipTrueToTracker");
    ASSERT_NE(truth, nullptr);
    EXPECT_EQ(truth->matrix, em.tipTrueToTracker.matrix());
    const Rigid3 expected = world.Truth(em.trueTime_s).tipToTracker;
    EXPECT_LT((truth->matrix - expected.matrix()).norm(), 1e-9);
    const std::string* label = FindField(frame.fields, "Distortion");
    ASSERT_NE(label, nullptr);
    distorted += *label != "none";
    const SequenceTransform* shaftBody = FindTransform(frame, "ShaftBodyToTracker");
    ASSERT_NE(shaftBody, nullptr);
    occluded += shaftBody->status == TransformStatus::kInvalid;
  }
  EXPECT_GT(distorted, 0);
  EXPECT_GT(occluded, 0);
  std::filesystem::remove(path);
}

TEST(RecordingTest, TheDeviceSetFileHoldsTheBuiltInSetup) {
  const WorldConfig file = ReadWorldConfig(PlusConfiguration::Load(EMTRUST_SIMULATOR_CONFIG));
  const WorldConfig built = DefaultWorldConfig();
  EXPECT_LT((file.shaftToShaftBody.matrix() - built.shaftToShaftBody.matrix()).norm(), 1e-12);
  EXPECT_LT((file.emBodyToTracker.matrix() - built.emBodyToTracker.matrix()).norm(), 1e-12);
  EXPECT_LT((file.laparoscope.cameraToLapBody.matrix() - built.laparoscope.cameraToLapBody.matrix())
                .norm(),
            1e-12);
  EXPECT_LT((file.ultrasound.ImageToTip() - built.ultrasound.ImageToTip()).norm(), 1e-12);
  EXPECT_EQ(file.emClock.latency_s, built.emClock.latency_s);
}

TEST(RecordingTest, ParseErrorsNameFileElementAndAttribute) {
  const PlusConfiguration bad = PlusConfiguration::Parse(
      "<PlusConfiguration><DataCollection><Device Id=\"EMTrustSimulator\" "
      "Type=\"EMTrustSimulator\">\n<EmTracker RateHz=\"fast\"/></Device></DataCollection>"
      "</PlusConfiguration>",
      "bad.xml");
  try {
    ReadWorldConfig(bad);
    FAIL();
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("bad.xml: line 2: <EmTracker RateHz>"),
              std::string::npos)
        << error.what();
  }
}

TEST(RecordingTest, NoiseThresholdKeepsTheFalseAlarmRate) {
  const WorldConfig config = DefaultWorldConfig();
  const double strict = NoiseDistrustThreshold(config, 0.001, 20000);
  const double loose = NoiseDistrustThreshold(config, 0.05, 20000);
  EXPECT_GT(strict, loose);
  // δ of pure noise: about 1.4 mm + 3 x 0.5° RMS in the EM sensor alone.
  EXPECT_GT(loose, 2.0);
  EXPECT_LT(strict, 15.0);
}

}  // namespace
}  // namespace emtrust::world
