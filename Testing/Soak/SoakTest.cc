// The soak of the whole chain in short (SoakChain.h; the benchmark runs it for 20 minutes): two
// minutes of the simulator's time at twice real time. Counts, not times: every EM sample's
// status downstream, every message sent to run in its recordings and every frame of them readable,
// the Overlay served, and the bridge's memory not growing beyond a bound that its buffers' warm-up
// cannot reach.
#include <gtest/gtest.h>
#include <unistd.h>

#include "SoakChain.h"

namespace emtrust::testing {
namespace {

TEST(Soak, TheWholeChainLosesNothingAndKeepsItsMemory) {
  SoakOptions options;
  options.emtrust = EMTRUST_EXECUTABLE;
  options.deviceSet = EMTRUST_SIMULATOR_CONFIG;
  options.folder =
      std::filesystem::path(::testing::TempDir()) / ("emtrust_soak_" + std::to_string(getpid()));
  options.simulated_s = 120.0;
  options.warmup_s = 30.0;
  options.speed = 2.0;
  options.videoWidth = 160;
  options.videoHeight = 128;
  options.bscanWidth = 205;
  options.bscanHeight = 154;
  const SoakResult r = RunSoak(options);
  std::filesystem::remove_all(options.folder);
  EXPECT_EQ(r.problems, "");
  auto count = [](const std::map<std::string, std::uint64_t>& counts, const char* name) {
    return counts.count(name) ? counts.at(name) : std::uint64_t(0);
  };
  const std::uint64_t em = count(r.delivered, "ShaftToEmTracker");
  EXPECT_GT(em, 3000u) << "40 Hz for two minutes, less the unsolvable samples";
  // Sent before run connected went to nobody, as PlusServer's would: a fraction of a second.
  EXPECT_LT(count(r.sent, "ShaftToEmTracker") - em, 200u);
  EXPECT_EQ(r.emDropped, 0u);
  EXPECT_GE(r.statusesMatched + 200, em);
  EXPECT_EQ(r.emRecorded, em);
  EXPECT_EQ(r.videoRecorded, count(r.delivered, "Video_Video"));
  EXPECT_EQ(r.bscansRecorded, count(r.delivered, "Image_Image"));
  EXPECT_GT(r.videoRecorded, 2500u);
  EXPECT_GT(r.overlays, 100u) << "the Overlay of the frames of flagged and unflagged samples";
  // After the warm-up nothing of its own is to grow; a quarter covers the allocator's slack.
  EXPECT_LT(r.runEnd.anonymous_kB, 1.25 * r.runWarm.anonymous_kB);
  EXPECT_LT(r.devicesEnd.anonymous_kB, 1.25 * r.devicesWarm.anonymous_kB);
  EXPECT_GT(r.first.samples, 1000u);
  EXPECT_GT(r.last.samples, 1000u);
}

}  // namespace
}  // namespace emtrust::testing
