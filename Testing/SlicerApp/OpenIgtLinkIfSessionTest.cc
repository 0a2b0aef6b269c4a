// EMTrust inside the real Slicer, fed by the real OpenIGTLinkIF: `emtrust devices` (the live
// simulator, as a PlusServer) serves both Slicer's OpenIGTLinkIF client connector and an
// `emtrust run` (the pipeline fed directly by the socket). EMTrust's panel is started on
// OpenIGTLinkIF's nodes, then on its own client; its session's downstream server gives every EM
// sample's distrust, matched by the sample's time stamp to `run`'s and to the pipeline's fed
// directly with the very messages the session received. Then the output nodes, their parents
// and the B-scan volume's geometry in Slicer's scene, against the frame the module's pipeline
// sent for the same time.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkMRMLIGTLConnectorNode.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <QPushButton>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "ChildProcess.h"
#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "IGTL/IgtlClient.h"
#include "IO/Config/PlusConfiguration.h"
#include "MRML/MrmlModuleCore.h"
#include "MRML/MrmlParameters.h"
#include "Pipeline/OnlinePipeline.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/SceneSink.h"
#include "Pipeline/UpstreamTiming.h"
#include "Report/TrustStatus.h"
#include "SlicerApp.h"
#include "qSlicerEMTrustModuleWidget.h"

namespace emtrust {
namespace {

using namespace testing;
using std::chrono::milliseconds;
using std::chrono::seconds;

// Every EM sample's distrust a client received, by the sample's time stamp (µs), and the latest
// B-scans' placement by theirs.
struct Received {
  std::map<long long, double> distrust;
  std::map<long long, ImageMessage> bscans;  // pixels dropped
  std::uint64_t statuses = 0;
};

long long Key(double time_s) { return std::llround(time_s * 1e6); }

void Drain(IgtlClient& client, Received* received) {
  std::string error;
  while (std::optional<Message> message = client.Pop()) {
    if (const auto* text = std::get_if<StringMessage>(&*message)) {
      if (text->deviceName != "EMTrustStatus") continue;
      const std::optional<TrustStatus> status = ParseTrustStatus(text->text, &error);
      if (!status) continue;
      ++received->statuses;
      if (!std::isnan(status->distrust)) received->distrust[Key(status->time_s)] = status->distrust;
    } else if (auto* image = std::get_if<ImageMessage>(&*message)) {
      if (image->deviceName != "Ultrasound") continue;
      image->pixels.clear();
      received->bscans[Key(image->timestamp_s)] = std::move(*image);
    }
  }
}

std::unique_ptr<IgtlClient> ClientOf(std::uint16_t port) {
  IgtlClientOptions options;
  options.port = port;
  options.maxQueued = 100000;
  auto client = std::make_unique<IgtlClient>(options);
  client->Start();
  return client;
}

struct Comparison {
  std::size_t common = 0;  // samples both evaluated
  std::size_t equal = 0;   // of them, with the same distrust within the tolerance
  double worst = 0.0;      // the largest difference among the common samples
  double median = 0.0;     // the median difference
};

// `tolerance` is relative (the status JSON carries 9 significant digits).
Comparison Compare(const Received& module, const Received& direct, double tolerance) {
  Comparison result;
  std::vector<double> differences;
  for (const auto& [time, distrust] : module.distrust) {
    const auto found = direct.distrust.find(time);
    if (found == direct.distrust.end()) continue;
    ++result.common;
    const double difference = std::abs(found->second - distrust);
    differences.push_back(difference);
    result.equal += difference <= tolerance * std::max(1.0, std::abs(distrust));
    result.worst = std::max(result.worst, difference);
  }
  if (!differences.empty()) {
    std::nth_element(differences.begin(), differences.begin() + differences.size() / 2,
                     differences.end());
    result.median = differences[differences.size() / 2];
  }
  return result;
}

// Every TRANSFORM the module's session received, in its order, with its arrival time: what
// OpenIGTLinkIF gave it (OnlineSession::SetTransformTap, on the session's tracking thread).
struct Tapped {
  std::mutex mutex;
  std::vector<std::pair<TransformMessage, double>> messages;
};

// Each evaluated EM sample's distrust, by its time stamp, as the pipeline publishes it (a known
// state's only, as the downstream status gives it).
class DistrustSink : public SceneSink {
 public:
  explicit DistrustSink(Received* into) : into_(into) {}
  void SetTransform(std::string_view, const Rigid3&, double) override {}
  void SetScalar(std::string_view name, double value, double) override {
    if (name == "Distrust") distrust_ = value;
  }
  void SetState(TrustState state, std::string_view, double time_s) override {
    if (state != TrustState::kUnknown) into_->distrust[Key(time_s)] = distrust_;
  }
  void SetImage(std::string_view, const SceneImage&) override {}

 private:
  Received* into_;
  double distrust_ = 0.0;
};

// The pipeline fed directly with what the module's session received, as the session sets it up
// (the calibration's settings, raw upstream timing, the default stale limit).
Received FeedPipeline(const std::string& calibration, const Tapped& tapped) {
  const PlusConfiguration configuration = PlusConfiguration::Load(calibration);
  OnlineSettings settings = ReadOnlineSettings(configuration, configuration.sourceName());
  ApplyUpstreamTiming(UpstreamTiming::kRaw, &settings);
  Received results;
  DistrustSink sink(&results);
  OnlinePipeline pipeline(settings, &sink);
  for (const auto& [message, arrival_s] : tapped.messages) {
    pipeline.OnMessage(message, arrival_s);
    pipeline.Tick(arrival_s);
  }
  return results;
}

// The simulator's device set without its ImageNames: the same devices, the tracking served only
// (the B-scans and video frames, rendered and sent, would take the machine's two cores).
std::string TrackingOnlyConfig(const std::filesystem::path& folder) {
  std::ifstream in(SimulatorConfig());
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t from = xml.find("<ImageNames>");
  const std::size_t to = xml.find("</ImageNames>");
  if (from != std::string::npos && to != std::string::npos) {
    xml.erase(from, to + std::string("</ImageNames>").size() - from);
  }
  const std::string path = (folder / "tracking-only.xml").string();
  std::ofstream(path) << xml;
  return path;
}

class SlicerAppSession : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = TestFolder();
    calibration_ = WriteSimulatorCalibration(folder_);
    const bool images = std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())
                            .find("BScan") != std::string::npos;
    devices_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"devices", "--config",
                                 images ? SimulatorConfig() : TrackingOnlyConfig(folder_),
                                 "--scenario", "paper-protocol", "--seed", "3", "--port", "0"},
        folder_ / "devices.log", milliseconds(60000));
    devicesPort_ = devices_->Port();
    ASSERT_NE(devicesPort_, 0) << devices_->Errors();
    run_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"run", "--upstream", "127.0.0.1:" + std::to_string(devicesPort_),
                                 "--listen", "0", "--calibration", calibration_},
        folder_ / "run.log", milliseconds(60000));
    const std::uint16_t runPort = run_->Port();
    ASSERT_NE(runPort, 0) << run_->Errors();
    direct_ = ClientOf(runPort);
    panel_ = OpenEMTrustPanel();
    ASSERT_TRUE(panel_);
  }

  void TearDown() override {
    if (panel_ && panel_->isRunning()) panel_->stop();
    SlicerScene()->Clear(false);
  }

  // EMTrust started from its panel with `input`, its session serving downstream too; what that
  // server and the reference sent over `duration` and then until `enough` holds (a loaded
  // machine gives fewer samples in a time; a minute more at most).
  void RunModule(
      ModuleParameters::Input input, std::chrono::milliseconds duration, Received* module,
      Received* direct, const std::function<void()>& started = [] {},
      const std::function<bool()>& enough = [] { return true; }) {
    MrmlModuleCore* core = EMTrustCore();
    ModuleParameters parameters;
    parameters.input = input;
    parameters.upstream = "127.0.0.1:" + std::to_string(devicesPort_);
    parameters.calibrationPath = calibration_;
    WriteParameters(parameters, core->parameterNode());
    panel_->updateFromParameterNode();
    QString error;
    ASSERT_TRUE(panel_->start(&error)) << error.toStdString();
    EXPECT_EQ(panel_->findChild<QPushButton*>("StartButton")->text(), "Stop");
    started();
    core->session()->Listen(0);
    moduleClient_ = ClientOf(core->session()->status().listenPort);
    ASSERT_TRUE(moduleClient_->WaitConnected(seconds(10)));
    Drain(*direct_, direct);  // the reference's earlier samples are matched too
    const auto until = std::chrono::steady_clock::now() + duration;
    ProcessEventsUntil(
        [&] {
          Drain(*moduleClient_, module);
          Drain(*direct_, direct);
          return std::chrono::steady_clock::now() >= until && enough();
        },
        duration + seconds(60));
    ProcessEventsFor(milliseconds(500));  // the reference's last samples may come a little later
    Drain(*moduleClient_, module);
    Drain(*direct_, direct);
  }

  vtkMRMLIGTLConnectorNode* ConnectOpenIgtLinkIf() {
    auto* connector = vtkMRMLIGTLConnectorNode::SafeDownCast(
        SlicerScene()->AddNewNodeByClass("vtkMRMLIGTLConnectorNode", "EMTrustDevices"));
    connector->SetTypeClient("127.0.0.1", devicesPort_);
    connector->Start();
    EXPECT_TRUE(ProcessEventsUntil(
        [&] { return connector->GetState() == vtkMRMLIGTLConnectorNode::StateConnected; },
        seconds(20)));
    return connector;
  }

  std::filesystem::path folder_;
  std::string calibration_;
  std::unique_ptr<ChildProcess> devices_;
  std::unique_ptr<ChildProcess> run_;
  std::uint16_t devicesPort_ = 0;
  std::unique_ptr<IgtlClient> direct_;
  std::unique_ptr<IgtlClient> moduleClient_;  // of the module's downstream server
  qSlicerEMTrustModuleWidget* panel_ = nullptr;
};

// On OpenIGTLinkIF's nodes the module's pipeline gets what OpenIGTLinkIF applies: each node's
// latest message per pass of its timer, stamped with the sender's time. Fed those same messages
// directly, the pipeline gives the same distrust, sample for sample; against `emtrust run` on the
// whole stream, the samples that came through are the same samples (same stamps), their distrust
// differing as far as the optical poses OpenIGTLinkIF skipped between them change it. On its own
// client the module gives `emtrust run`'s distrust.
TEST_F(SlicerAppSession, OnOpenIgtLinkIfsNodesAndItsOwnClientTheDistrustIsThePipelinesFedDirectly) {
  ConnectOpenIgtLinkIf();
  Received viaNodes, direct;
  Tapped tapped;
  const HostClock clock;
  RunModule(
      ModuleParameters::Input::kNodes, seconds(8), &viaNodes, &direct,
      [&] {
        EMTrustCore()->session()->SetTransformTap(
            std::make_shared<const OnlineSession::TransformTap>(
                [&](const TransformMessage& message) {
                  std::lock_guard<std::mutex> lock(tapped.mutex);
                  tapped.messages.emplace_back(message, clock.Now());
                }));
      },
      [&] { return viaNodes.distrust.size() >= 120; });
  const MrmlNodeInput* input = EMTrustCore()->nodeInput();
  ASSERT_TRUE(input);
  EXPECT_GT(input->forwarded(), 100u);
  EXPECT_EQ(input->messageStamped(), input->forwarded())
      << "every message stamped with the time OpenIGTLinkIF keeps";
  panel_->stop();
  EXPECT_FALSE(panel_->isRunning());
  EXPECT_EQ(panel_->findChild<QPushButton*>("StartButton")->text(), "Start");

  const Received refed = FeedPipeline(calibration_, tapped);
  const Comparison same = Compare(viaNodes, refed, 1e-8);
  const Comparison live = Compare(viaNodes, direct, 1e-8);
  std::cout << "OpenIGTLinkIF's nodes: " << viaNodes.distrust.size() << " samples of the "
            << direct.distrust.size() << " `emtrust run` evaluated; fed the same messages, the "
            << "pipeline gives " << same.equal << " of " << same.common << " the same distrust; "
            << "against `run`: " << live.common << " common, median difference " << live.median
            << ", largest " << live.worst << "\n";
  EXPECT_GT(same.common, 50u);
  EXPECT_GE(same.equal, 0.98 * same.common);
  // Every sample is one `run` evaluated too, but at the window's two ends, where one of the two
  // clients may have had it and the other not yet.
  EXPECT_GE(live.common + 2, viaNodes.distrust.size()) << "a sample `run` never evaluated";

  Received viaClient, direct2;
  RunModule(
      ModuleParameters::Input::kUpstream, seconds(6), &viaClient, &direct2, [] {},
      [&] { return viaClient.distrust.size() >= 160; });
  EXPECT_EQ(EMTrustCore()->nodeInput(), nullptr);
  panel_->stop();
  const Comparison own = Compare(viaClient, direct2, 1e-8);
  std::cout << "own client: " << viaClient.distrust.size() << " samples, " << own.common
            << " also `run`'s, " << own.equal << " equal, largest difference " << own.worst << "\n";
  EXPECT_GT(own.common, 100u);
  EXPECT_GE(own.equal, 0.98 * own.common);
}

// A B-scan frame's corners in the tracker frame: through the IJK to RAS of Slicer's volume, and
// through a sent IMAGE's pose and spacing.
Eigen::Vector3d CornerInScene(vtkMatrix4x4* ijkToWorld, int i, int j) {
  const double ijk[4] = {double(i), double(j), 0.0, 1.0};
  double world[4];
  ijkToWorld->MultiplyPoint(ijk, world);
  return {world[0], world[1], world[2]};
}

Eigen::Vector3d CornerSent(const ImageMessage& image, int i, int j) {
  return image.imageToReference *
         Eigen::Vector3d(i * image.spacing_mm.x(), j * image.spacing_mm.y(), 0.0);
}

TEST_F(SlicerAppSession, OutputNodesTheirParentsAndTheBScanVolumeInSlicersScene) {
  vtkMRMLIGTLConnectorNode* connector = ConnectOpenIgtLinkIf();
  Received module, direct;
  RunModule(ModuleParameters::Input::kNodes, seconds(5), &module, &direct);
  panel_->stop();  // the scene keeps what was written last
  vtkMRMLScene* scene = SlicerScene();

  for (const char* name :
       {"ShaftToTracker", "TipToTracker", "TipRedundToTracker", "ImageToTracker"}) {
    auto* node = vtkMRMLLinearTransformNode::SafeDownCast(scene->GetFirstNodeByName(name));
    ASSERT_TRUE(node) << name;
    EXPECT_EQ(node->GetParentTransformNode(), nullptr) << name << " is under the world";
    const char* state = node->GetAttribute("EMTrust.State");
    ASSERT_TRUE(state) << name;
    EXPECT_TRUE(std::string("OK DISTORTED CORRECTED UNKNOWN").find(state) != std::string::npos)
        << state;
    EXPECT_STREQ(node->GetAttribute("EMTrust.Origin"), "output") << name;
  }
  // OpenIGTLinkIF's own nodes, never written by EMTrust, are the parents of what hangs under them.
  for (const char* name :
       {"ShaftBodyToTracker", "EmBodyToTracker", "TipToEmTracker", "ShaftToEmTracker"}) {
    vtkMRMLNode* node = scene->GetFirstNodeByName(name);
    ASSERT_TRUE(vtkMRMLLinearTransformNode::SafeDownCast(node)) << name;
    EXPECT_EQ(node->GetAttribute("EMTrust.Origin"), nullptr) << name << " is OpenIGTLinkIF's";
    EXPECT_TRUE(connector->GetDeviceFromIncomingMRMLNode(node->GetID())) << name;
  }
  auto* emTracker =
      vtkMRMLLinearTransformNode::SafeDownCast(scene->GetFirstNodeByName("EmTrackerToEmBody"));
  ASSERT_TRUE(emTracker);
  ASSERT_TRUE(emTracker->GetParentTransformNode());
  EXPECT_STREQ(emTracker->GetParentTransformNode()->GetName(), "EmBodyToTracker");

  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(
      scene->GetFirstNode("Ultrasound", "vtkMRMLScalarVolumeNode"));
  ASSERT_TRUE(bscan && bscan->GetImageData());
  ASSERT_TRUE(bscan->GetParentTransformNode());
  EXPECT_STREQ(bscan->GetParentTransformNode()->GetName(), "ImageToTracker");
  int dims[3];
  bscan->GetImageData()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 820);
  EXPECT_EQ(dims[1], 616);
  EXPECT_EQ(dims[2], 1);
  const char* time = bscan->GetAttribute("EMTrust.Time_s");
  ASSERT_TRUE(time);
  // Sent before the scene showed it; what the client still had in its socket comes after stop.
  ProcessEventsUntil(
      [&] {
        Drain(*moduleClient_, &module);
        return module.bscans.count(Key(std::stod(time))) > 0;
      },
      seconds(10));
  const auto sent = module.bscans.find(Key(std::stod(time)));
  ASSERT_NE(sent, module.bscans.end()) << "the module sent no B-scan stamped " << time;
  vtkNew<vtkMatrix4x4> ijkToWorld;
  bscan->GetIJKToRASMatrix(ijkToWorld);
  vtkNew<vtkMatrix4x4> imageToWorld;
  bscan->GetParentTransformNode()->GetMatrixTransformToWorld(imageToWorld);
  vtkMatrix4x4::Multiply4x4(imageToWorld, ijkToWorld, ijkToWorld);
  for (const auto& [i, j] :
       {std::pair{0, 0}, std::pair{819, 0}, std::pair{0, 615}, std::pair{819, 615}}) {
    EXPECT_LT((CornerInScene(ijkToWorld, i, j) - CornerSent(sent->second, i, j)).norm(), 0.01)
        << "corner " << i << ", " << j;
  }
}

}  // namespace
}  // namespace emtrust
