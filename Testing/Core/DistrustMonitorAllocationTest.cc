// The per-EM-sample path (optical samples in, distrust and correction out) must allocate
// nothing once the monitor is built: it runs at the tracker's rate for hours.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Tracking/DistrustMonitor.h"
#include "Core/Tracking/TipEstimator.h"
#include "Support/AllocationCounter.h"
#include "Support/SyntheticSetup.h"

namespace emtrust {
namespace {

// The setup's true hand-eye transforms, threshold 5.
DistrustSettings SettingsOf(const testing::SyntheticSetup& setup) {
  DistrustSettings settings;
  settings.shaftToShaftBody = setup.shaftToShaftBody;
  settings.emTrackerToEmBody = setup.emTrackerToEmBody;
  settings.threshold = 5.0;
  return settings;
}

TEST(DistrustMonitorAllocationTest, AddingAndEvaluatingSamplesAllocatesNothing) {
  testing::Random random(60);
  const testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);
  DistrustMonitor monitor(SettingsOf(setup), 64);
  const HandEyeStation station =
      setup.NoisyStation(random, setup.RandomShaftToEmTracker(random, 1.0));
  const Rigid3 tip = station.shaftToEmTracker * setup.tipToShaft;
  SampleResult result;

  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {  // more samples than the ring holds: wraps around
    const double time_s = i / 60.0;
    monitor.AddShaftBodyToTracker(time_s, station.shaftBodyToTracker, TransformStatus::kOk);
    monitor.AddEmBodyToTracker(time_s, station.emBodyToTracker, TransformStatus::kOk);
    monitor.Evaluate(time_s - 0.005, station.shaftToEmTracker, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);
    monitor.Evaluate(time_s + 1.0, station.shaftToEmTracker, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);  // stale: the reason text is formatted too
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  EXPECT_EQ(result.state, TrustState::kUnknown);
}

// The bending model's per-sample fits (raw, redundancy-corrected, vision) and the fused tip too,
// through cold restarts as well as warm starts.
TEST(DistrustMonitorAllocationTest, TheTipEstimatorAllocatesNothing) {
  testing::Random random(61);
  const testing::SyntheticSetup setup = testing::SyntheticSetup::Make(random);
  DistrustMonitor monitor(SettingsOf(setup), 64);
  TipEstimatorSettings tipSettings;
  tipSettings.fit.model.length_mm = 30.0;
  tipSettings.fit.model.tipToBendEnd.translation() = Eigen::Vector3d(0.0, 0.0, 8.0);
  TipEstimator estimator(tipSettings);
  const HandEyeStation station =
      setup.NoisyStation(random, setup.RandomShaftToEmTracker(random, 1.0));
  SampleResult result;

  const std::size_t before = testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {
    const double time_s = i / 60.0;
    monitor.AddShaftBodyToTracker(time_s, station.shaftBodyToTracker, TransformStatus::kOk);
    monitor.AddEmBodyToTracker(time_s, station.emBodyToTracker, TransformStatus::kOk);
    // Every tenth sample jumps far (a cold restart), the others bend slowly.
    const Bending bending{i % 10 == 0 ? -0.9 : 0.5 * std::sin(0.01 * i), 0.3};
    const Rigid3 tip = station.shaftToEmTracker * TipToShaftOf(tipSettings.fit.model, bending);
    monitor.Evaluate(time_s - 0.005, station.shaftToEmTracker, TransformStatus::kOk, &tip,
                     TransformStatus::kOk, &result);
    estimator.Update(&result, i % 3 == 0 ? &result.tipToTracker : nullptr);
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  EXPECT_TRUE(result.hasModel);
}

}  // namespace
}  // namespace emtrust
