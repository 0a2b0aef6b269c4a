// The live simulator as a device source: merged in timestamp order, each device at its rate,
// the same measurements as the batch simulation of the same seed, images of the set's sizes.
#include <gtest/gtest.h>

#include <map>

#include "Simulation/Live/SimulatorSource.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

const DeviceTransform* Find(const DeviceSample& sample, const std::string& name) {
  for (const DeviceTransform& t : sample.transforms) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

TEST(SimulatorSource, MergesTheDevicesInTimestampOrderEachAtItsRate) {
  const WorldConfig config = DefaultWorldConfig();
  SimulatorSource source(config, "freehand", 9, VideoSize{160, 128});
  std::map<std::string, int> counts;
  double last_s = -1.0;
  while (true) {
    const std::optional<DeviceSample> sample = source.Next();
    ASSERT_TRUE(sample);
    if (sample->timestamp_s > 2.0) break;
    EXPECT_GE(sample->timestamp_s, last_s);
    last_s = sample->timestamp_s;
    if (Find(*sample, "EmBodyToTracker")) ++counts["optical"];
    if (Find(*sample, "TipToEmTracker")) ++counts["em"];
    for (const DeviceImage& image : sample->images) {
      ++counts[image.frame];
      const int components = image.frame == "Video" ? 3 : 1;
      EXPECT_EQ(image.pixels->size(), std::size_t(image.width * image.height * components));
      EXPECT_EQ(image.width, image.frame == "Video" ? 160 : 820);
    }
  }
  // Two seconds of timestamps, less each device's latency.
  EXPECT_NEAR(counts["optical"], 60 * (2.0 - 0.004), 2);
  EXPECT_NEAR(counts["em"], 40 * (2.0 - 0.035), 2);
  EXPECT_NEAR(counts["Image"], 30 * (2.0 - 0.080), 2);
  EXPECT_NEAR(counts["Video"], 25 * (2.0 - 0.060), 2);
}

// Served, each device is a lane of its own (rendering a frame holds up no tracker's sample): the
// lanes give every device's samples, bit for bit, as the merged source gives them.
TEST(SimulatorSource, ItsLanesGiveEachDevicesSamplesAsTheMergedSourceDoes) {
  const WorldConfig config = DefaultWorldConfig();
  SimulatorSource merged(config, "paper-protocol", 5, VideoSize{64, 48});
  SimulatorSource served(config, "paper-protocol", 5, VideoSize{64, 48});
  std::vector<std::unique_ptr<DeviceSource>> lanes = served.TakeLanes();
  ASSERT_EQ(lanes.size(), 4u);
  EXPECT_FALSE(served.Next()) << "a source split into lanes gives nothing itself";
  std::vector<std::optional<DeviceSample>> next(lanes.size());
  for (std::size_t i = 0; i < lanes.size(); ++i) next[i] = lanes[i]->Next();
  for (int k = 0; k < 400; ++k) {
    const DeviceSample expected = *merged.Next();
    // The lane whose next sample it is: the one with that timestamp.
    std::size_t lane = lanes.size();
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      if (next[i] && next[i]->timestamp_s == expected.timestamp_s) lane = i;
    }
    ASSERT_LT(lane, lanes.size()) << "sample " << k << " at " << expected.timestamp_s;
    const DeviceSample& got = *next[lane];
    ASSERT_EQ(got.transforms.size(), expected.transforms.size()) << k;
    for (std::size_t t = 0; t < got.transforms.size(); ++t) {
      EXPECT_EQ(got.transforms[t].name, expected.transforms[t].name);
      EXPECT_EQ(got.transforms[t].matrix, expected.transforms[t].matrix) << k;
      EXPECT_EQ(got.transforms[t].status, expected.transforms[t].status);
    }
    ASSERT_EQ(got.images.size(), expected.images.size()) << k;
    for (std::size_t i = 0; i < got.images.size(); ++i) {
      EXPECT_EQ(*got.images[i].pixels, *expected.images[i].pixels) << k;
    }
    next[lane] = lanes[lane]->Next();
  }
}

TEST(SimulatorSource, MeasuresWhatTheBatchSimulationOfTheSameSeedRecords) {
  const WorldConfig config = DefaultWorldConfig();
  SimulatorSource source(config, "freehand", 4, VideoSize{64, 48});
  const TrackingRecord record = SimulateTracking(source.world(), 4);
  std::size_t em = 0;
  while (em < 20) {
    const DeviceSample sample = *source.Next();
    const DeviceTransform* tip = Find(sample, "TipToEmTracker");
    if (tip == nullptr) continue;
    EXPECT_DOUBLE_EQ(sample.timestamp_s, record.em[em].time_s);
    EXPECT_TRUE(tip->matrix.isApprox(record.em[em].tip.pose.matrix(), 1e-12));
    ++em;
  }
}

TEST(SimulatorSource, StartsTheScenarioOverAtItsEnd) {
  const WorldConfig config = DefaultWorldConfig();
  SimulatorSource source(config, "tipaxis-calibration", 2, VideoSize{64, 48});
  const double duration_s = source.world().duration_s();
  std::optional<DeviceSample> sample;
  do {
    sample = source.Next();
  } while (sample->timestamp_s < duration_s + 1.0);
  EXPECT_FALSE(sample->transforms.empty() && sample->images.empty());
}

}  // namespace
}  // namespace emtrust::world
