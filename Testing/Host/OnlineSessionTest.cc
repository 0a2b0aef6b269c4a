// The host session for real: the simulator in this process, an OpenIGTLink upstream on loopback,
// the downstream server read by a client, tuning, recording, a calibration swapped while running.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "Core/Geometry/InputError.h"
#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "Host/SimulatorCalibration.h"
#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/OnlineRig.h"
#include "Scene/SceneModel.h"

namespace emtrust {
namespace {

constexpr std::chrono::seconds kWait{30};

// Polls `done` (dispatching the model's changes, as a host's timer does) until it holds or the
// bounded wait is over.
template <class Predicate>
bool WaitUntil(SceneModel* model, Predicate done, std::chrono::seconds timeout = kWait) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (model) model->DispatchChanges();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

UpstreamSpec Simulator(const std::string& scenario) {
  UpstreamSpec spec;
  spec.kind = UpstreamSpec::Kind::kSimulator;
  spec.scenario = scenario;
  spec.seed = 3;
  spec.videoWidth_px = 360;
  spec.videoHeight_px = 288;
  return spec;
}

IgtlServerOptions LoopbackAnyPort() {
  IgtlServerOptions options;
  options.port = 0;
  return options;
}

// An upstream device server on loopback sending the rig's tracking at 250 Hz, until destroyed.
class RigServer {
 public:
  explicit RigServer(testing::OnlineRig& rig) : server_(LoopbackAnyPort()) {
    server_.Start();
    thread_ = std::thread([this, &rig] {
      const HostClock clock;
      for (int i = 0; !stop_; ++i) {
        for (Message& m : rig.TrackingSample(i * 0.004)) {
          std::get<TransformMessage>(m).timestamp_s = clock.Now();
          server_.Broadcast(m);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(4));
      }
    });
  }
  ~RigServer() {
    stop_ = true;
    thread_.join();
    server_.Stop();
  }
  UpstreamSpec spec() const {
    UpstreamSpec spec;
    spec.port = server_.port();
    return spec;
  }

 private:
  IgtlServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(OnlineSession, TheSimulatorInThisProcessFillsTheSceneWithTruthBesideTheResults) {
  SceneModel model;
  OnlineSession session(SimulatorCalibration(DefaultSimulatorConfig()), &model);
  session.Connect(Simulator("freehand"));
  ASSERT_TRUE(WaitUntil(&model,
                        [&] {
                          const auto status = model.Node("EMTrustStatus");
                          return status && status->updates > 80 && model.Node("Overlay") &&
                                 model.Node("Ultrasound") && model.Node("TipError_mm");
                        }))
      << "evaluated " << session.status().evaluatedSamples;
  const SessionStatus status = session.status();
  EXPECT_EQ(status.upstream, LinkState::kConnected);
  EXPECT_EQ(status.upstreamDescription, "simulator freehand, seed 3");
  std::map<std::string, std::string> types;
  for (const StreamStatus& stream : status.streams) types[stream.name] = stream.type;
  EXPECT_EQ(types["ShaftToEmTracker"], "TRANSFORM");
  EXPECT_EQ(types["Image_Image"], "IMAGE");
  EXPECT_EQ(types["Video_Video"], "IMAGE");
  EXPECT_EQ(model.Node("TipTrueToTracker")->origin, NodeOrigin::kTruth);
  EXPECT_EQ(model.Node("Overlay")->image->width, 360);
  EXPECT_EQ(model.Node("Overlay")->image->format, PixelFormat::kRgb8);
  std::uint64_t cursor = 0;
  std::vector<DistrustSample> history;
  model.ReadHistory(&cursor, &history);
  int evaluated = 0;
  int withTruth = 0;
  for (const DistrustSample& s : history) {
    if (s.state != TrustState::kOk && s.state != TrustState::kDistorted) continue;
    ++evaluated;
    withTruth += std::isfinite(s.tipError_mm);
  }
  EXPECT_GT(evaluated, 20);
  // Every sample with a tip: all but the first, which the pipeline evaluates before it knows
  // that a tip sensor reports (OnlinePipeline.h).
  EXPECT_EQ(withTruth, evaluated - 1);
  session.Disconnect();
  EXPECT_EQ(session.status().upstream, LinkState::kIdle);
}

TEST(OnlineSession, ItsDownstreamServerSendsWhatRunSendsAndNoTruth) {
  SceneModel model;
  OnlineSession session(SimulatorCalibration(DefaultSimulatorConfig()), &model);
  session.Listen(0);
  IgtlClientOptions options;
  options.port = session.status().listenPort;
  options.limits.maxBodyBytes = 64u << 20;
  IgtlClient client(options);
  client.Start();
  ASSERT_TRUE(client.WaitConnected(std::chrono::seconds(5)));
  session.Connect(Simulator("freehand"));
  std::set<std::string> received;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline &&
         !(received.count("TRANSFORM ShaftToTracker") && received.count("IMAGE Overlay") &&
           received.count("IMAGE Ultrasound") && received.count("STRING EMTrustStatus"))) {
    if (const auto m = client.Pop(std::chrono::milliseconds(100))) {
      received.insert(std::string(DeviceType(*m)) + " " + DeviceName(*m));
    }
  }
  EXPECT_TRUE(received.count("TRANSFORM ShaftToTracker"));
  EXPECT_TRUE(received.count("TRANSFORM TipToTracker"));
  EXPECT_TRUE(received.count("IMAGE Overlay"));
  EXPECT_TRUE(received.count("IMAGE Ultrasound"));
  EXPECT_TRUE(received.count("STRING EMTrustStatus"));
  EXPECT_FALSE(received.count("TRANSFORM TipTrueToTracker"));
  EXPECT_EQ(session.status().downstreamClients, 1u);
  session.StopListening();
  EXPECT_FALSE(session.status().listening);
  client.Stop();
}

TEST(OnlineSession, ATuningChangesTheStateOfTheNextSamples) {
  testing::OnlineRig rig;
  rig.emError.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // δ = 3 mm
  RigServer upstream(rig);
  SceneModel model;
  OnlineSession session(testing::RigCalibrationFile(rig), &model);
  session.Connect(upstream.spec());
  const auto state = [&] {
    const auto status = model.Node("EMTrustStatus");
    return status ? status->state : TrustState::kUnknown;
  };
  ASSERT_TRUE(WaitUntil(&model, [&] { return state() == TrustState::kDistorted; }));
  PipelineTuning tuning = session.tuning();
  EXPECT_DOUBLE_EQ(tuning.threshold, 1.0);
  tuning.threshold = 5.0;
  session.Apply(tuning);
  EXPECT_DOUBLE_EQ(session.tuning().threshold, 5.0);
  EXPECT_TRUE(WaitUntil(&model, [&] { return state() == TrustState::kOk; }));
  tuning.threshold = 2.0;
  session.Apply(tuning);
  EXPECT_TRUE(WaitUntil(&model, [&] { return state() == TrustState::kDistorted; }));
}

TEST(OnlineSession, ItRecordsWhatArrivesAndKeepsItWhenStopped) {
  testing::OnlineRig rig;
  RigServer upstream(rig);
  OnlineSession session(testing::RigCalibrationFile(rig), nullptr);
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("emtrust_session_" + std::to_string(::getpid()) + ".igs.mha");
  session.StartRecording(path.string());
  session.Connect(upstream.spec());
  ASSERT_TRUE(WaitUntil(nullptr, [&] { return session.status().recordedMessages > 200; }));
  EXPECT_TRUE(session.status().recording);
  session.StopRecording();
  EXPECT_FALSE(session.status().recording);
  const Sequence recording = ReadSequence(path.string());
  std::size_t shaftSamples = 0;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    shaftSamples += FindTransform(recording.frame(i), "ShaftToEmTracker") != nullptr;
  }
  EXPECT_GT(shaftSamples, 40u);
  std::filesystem::remove(path);
  EXPECT_THROW(session.StartRecording("recording.txt"), InputError);
}

TEST(OnlineSession, ABadCalibrationIsRefusedAndTheRunningOneKept) {
  testing::OnlineRig rig;
  rig.emError.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  RigServer upstream(rig);
  SceneModel model;
  OnlineSession session(testing::RigCalibrationFile(rig), &model);
  session.Connect(upstream.spec());
  EXPECT_THROW(
      session.SetCalibration(PlusConfiguration::Parse("<PlusConfiguration/>", "empty.xml")),
      InputError);
  const std::uint64_t before = session.status().evaluatedSamples;
  EXPECT_TRUE(WaitUntil(&model, [&] { return session.status().evaluatedSamples > before + 50; }));
  // A new calibration with a higher threshold takes over, the link kept.
  PlusConfiguration higher = testing::RigCalibrationFile(rig);
  higher.SetNumberAttribute("EMTrust", "DistrustThreshold", 10.0);
  session.SetCalibration(higher);
  EXPECT_DOUBLE_EQ(session.tuning().threshold, 10.0);
  EXPECT_TRUE(WaitUntil(&model, [&] {
    const auto status = model.Node("EMTrustStatus");
    return status && status->state == TrustState::kOk;
  }));
  EXPECT_EQ(session.status().connections, 1u);
}

TEST(OnlineSession, AnUnreachableUpstreamStaysConnectingWithItsError) {
  SceneModel model;
  OnlineSession session(SimulatorCalibration(DefaultSimulatorConfig()), &model);
  UpstreamSpec nobody;
  nobody.port = 1;
  session.Connect(nobody);
  EXPECT_TRUE(WaitUntil(&model, [&] { return !session.status().lastError.empty(); }));
  EXPECT_EQ(session.status().upstream, LinkState::kConnecting);
  EXPECT_TRUE(WaitUntil(&model, [&] {
    const auto status = model.Node("EMTrustStatus");
    return status && status->state == TrustState::kUnknown && !status->reason.empty();
  }));
  UpstreamSpec badScenario = Simulator("no-such-scenario");
  EXPECT_THROW(session.Connect(badScenario), InputError);
  EXPECT_EQ(session.status().upstream, LinkState::kIdle);
}

}  // namespace
}  // namespace emtrust
