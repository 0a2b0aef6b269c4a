// The paper-protocol scenario reproduces the population of errors of the paper's experiment
// (Feuerstein 2008, Table 3), and the mild protocol stays mild.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {
namespace {

struct RawTipErrors {
  double distortedMean_mm = 0.0;
  double distortedMax_mm = 0.0;
  double distortedAbove10mmShare = 0.0;
  double undistortedRms_mm = 0.0;
};

// The raw tip errors of the recorded samples, distorted (plate or rod) and undistorted apart.
RawTipErrors ErrorsOf(const std::string& scenario, std::uint64_t seed) {
  const WorldConfig config = DefaultWorldConfig();
  const World world(config, MakeScenario(scenario, config, seed, std::nullopt));
  const TrackingRecord record = SimulateTracking(world, seed);
  RawTipErrors errors;
  double distortedSum_mm = 0.0;
  double undistortedSquares_mm2 = 0.0;
  long distorted = 0, above10mm = 0, undistorted = 0;
  for (const EmSample& sample : record.em) {
    if (!sample.recording || !sample.tip.valid) continue;
    const double error_mm = sample.tipError_mm;
    if (std::strcmp(sample.distortion, "none") == 0) {
      ++undistorted;
      undistortedSquares_mm2 += error_mm * error_mm;
      continue;
    }
    ++distorted;
    distortedSum_mm += error_mm;
    errors.distortedMax_mm = std::max(errors.distortedMax_mm, error_mm);
    if (error_mm > 10.0) ++above10mm;
  }
  EXPECT_GT(distorted, 3000);
  EXPECT_GT(undistorted, 600);
  errors.distortedMean_mm = distortedSum_mm / double(distorted);
  errors.distortedAbove10mmShare = double(above10mm) / double(distorted);
  errors.undistortedRms_mm = std::sqrt(undistortedSquares_mm2 / double(undistorted));
  return errors;
}

// The paper's distorted overlay errors: 10.03 mm mean, 12.71 mm RMS, 39.84 mm maximum; the
// issue's population: mean 8–12 mm, maximum ≥ 30 mm, at least 10 % above 10 mm, and an
// undistorted RMS within the EM tracker's stated accuracy (≤ 2 mm).
TEST(PaperProtocolTest, DistortedSamplesHaveThePapersErrors) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RawTipErrors errors = ErrorsOf("paper-protocol", seed);
    EXPECT_GE(errors.distortedMean_mm, 8.0);
    EXPECT_LE(errors.distortedMean_mm, 12.0);
    EXPECT_GE(errors.distortedMax_mm, 30.0);
    EXPECT_GE(errors.distortedAbove10mmShare, 0.10);
    EXPECT_LE(errors.undistortedRms_mm, 2.0);
  }
}

TEST(PaperProtocolTest, MildProtocolKeepsTheMetalFarther) {
  const RawTipErrors mild = ErrorsOf("mild-protocol", 1);
  const RawTipErrors paper = ErrorsOf("paper-protocol", 1);
  EXPECT_LT(mild.distortedMean_mm, 4.0);
  EXPECT_LT(mild.distortedMean_mm, 0.5 * paper.distortedMean_mm);
  // The same transducer poses and noise: undistorted samples are alike.
  EXPECT_NEAR(mild.undistortedRms_mm, paper.undistortedRms_mm, 0.2);
}

}  // namespace
}  // namespace emtrust::world
