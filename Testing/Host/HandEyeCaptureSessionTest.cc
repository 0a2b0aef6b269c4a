// The session's live streams into a guided hand-eye capture: the in-process simulator's
// calibration session, through OnlineSession::SetHandEyeCapture, as the calibration panel runs it.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "Host/OnlineSession.h"
#include "Pipeline/HandEyeCapture.h"
#include "Scene/SceneModel.h"
#include "Simulation/World/TrueCalibration.h"
#include "Simulation/World/WorldConfigFile.h"

namespace emtrust {
namespace {

PlusConfiguration SimulatorCalibration() {
  PlusConfiguration configuration = PlusConfiguration::Load(EMTRUST_SIMULATOR_CONFIG);
  world::WriteTrueCalibration(world::ReadWorldConfig(configuration), 0.01, &configuration);
  return configuration;
}

template <typename Predicate>
bool WaitUntil(Predicate done, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(HandEyeCaptureSession, TheSessionsStreamsFeedTheCaptureUntilItIsUnset) {
  const PlusConfiguration calibration = SimulatorCalibration();
  SceneModel model;
  OnlineSession session(calibration, &model);
  auto capture = std::make_shared<HandEyeCapture>(CaptureOptionsFor(calibration));
  session.SetHandEyeCapture(capture);
  UpstreamSpec spec;
  spec.kind = UpstreamSpec::Kind::kSimulator;
  spec.scenario = "handeye-calibration";
  spec.videoWidth_px = 360;
  spec.videoHeight_px = 288;
  // A smaller video than the camera's: without the vision-based correction, which wants the
  // calibrated size.
  PipelineTuning tuning = session.tuning();
  tuning.visionCorrection = false;
  session.Apply(tuning);
  session.Connect(spec);
  // Three holds of 0.5 s, 1.5 s apart, in real time.
  ASSERT_TRUE(WaitUntil([&] { return capture->status().stations >= 3; }, std::chrono::seconds(20)))
      << capture->status().hint;
  EXPECT_NO_THROW(capture->Solve());
  session.SetHandEyeCapture(nullptr);
  const std::uint64_t samples = capture->status().emSamples;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(capture->status().emSamples, samples);
  EXPECT_GT(session.status().evaluatedSamples, 0u);  // the pipeline ran beside it
  session.Disconnect();
}

}  // namespace
}  // namespace emtrust
