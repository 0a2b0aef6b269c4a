#pragma once

#include <memory>
#include <string>
#include <vector>

#include "IGTL/Devices/ServePlan.h"
#include "Pipeline/OnlinePipeline.h"
#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"
#include "Simulation/Live/SimulatorSource.h"

namespace emtrust::testing {

// A real scene model fed by the real online pipeline as a host feeds it: every message goes to
// the pipeline, the received transforms also to the model (SetUpstreamTransform), and the
// calibration's constant transforms once (SetCalibration).
class PipelineFeed {
 public:
  explicit PipelineFeed(const OnlineSettings& settings);
  void Send(const Message& message, double now_s);
  void Tick(double now_s) { pipeline_.Tick(now_s); }

  SceneModel model;
  OnlinePipeline& pipeline() { return pipeline_; }

 private:
  std::unique_ptr<SceneSink> writer_;
  OnlinePipeline pipeline_;
};

// The synthetic rig of the pipeline's tests (Testing/Pipeline/OnlineRig.h): tracking at 250 Hz,
// B-scans and video frames of chosen pixels.
struct RigFeed {
  RigFeed();
  // Tracker samples from `from_s` for `duration_s`, each received at its own time.
  void Track(double from_s, double duration_s);
  // A B-scan of the rig's size whose left half is `left`, right half `right`.
  void BScan(double time_s, std::uint8_t left, std::uint8_t right);
  void Video(const ImageMessage& frame);

  OnlineRig rig;
  PipelineFeed feed;
};

// The real simulator in this process, as `emtrust devices` serves it (the project's simulator
// device set through a ServePlan) and with its true calibration; its ground truth
// (TipTrueToTracker) goes to the model as a host with a simulator writes it.
class SimulatorFeed {
 public:
  SimulatorFeed(const std::string& scenario, std::uint64_t seed);
  // Every sample up to `until_s` on the simulator's clock.
  void RunUntil(double until_s);

  PipelineFeed& feed() { return *feed_; }
  SceneModel& model() { return feed_->model; }
  const OnlineSettings& settings() const { return settings_; }

 private:
  static std::vector<ServePlan> PlansOf(const world::SimulatorSource& source);

  world::SimulatorSource source_;
  std::vector<ServePlan> plans_;
  OnlineSettings settings_;
  std::unique_ptr<PipelineFeed> feed_;
  std::unique_ptr<SceneSink> truth_;
};

}  // namespace emtrust::testing
