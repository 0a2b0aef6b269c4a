// `emtrust run` against upstreams that behave as real PlusServers do, the real binaries on
// loopback with bounded waits: `emtrust devices` sending each IMAGE's spacing as PlusServer does
// (single precision, different in the seventh digit from frame to frame), recorded by
// `run --record` frame for frame, on a synthetic recording and on PLUS's own N-wire recording.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>
#include <thread>

#include "ChildProcess.h"
#include "IGTL/IgtlClient.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using Process = testing::ChildProcess;
constexpr milliseconds kWait{20000};

// Waits until `text` appears in the process's standard error; false after the bound.
bool WaitForText(const Process& process, const std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline) {
    if (process.Errors().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return false;
}

// The time one loop of a replayed recording takes (ReplaySource: its span and one mean interval).
double LoopDuration_s(const Sequence& recording) {
  const double span_s =
      recording.frames().back().timestamp_s - recording.frames().front().timestamp_s;
  return span_s + span_s / double(recording.frameCount() - 1);
}

std::size_t PixelHash(const Sequence& sequence, std::size_t frame) {
  const auto* pixels = reinterpret_cast<const char*>(sequence.FramePixels(frame));
  return std::hash<std::string_view>()({pixels, sequence.geometry().FrameBytes()});
}

std::set<std::size_t> FrameHashes(const Sequence& sequence) {
  std::set<std::size_t> hashes;
  for (std::size_t k = 0; k < sequence.frameCount(); ++k) hashes.insert(PixelHash(sequence, k));
  return hashes;
}

class UpstreamCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_upstream_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    EMTrustCalibration calibration;
    calibration.shaftToShaftBody = Rigid3::Identity();
    calibration.emTrackerToEmBody = Rigid3::Identity();
    calibration.distrustThreshold = 1.0;
    PlusConfiguration file;
    WriteCalibration(calibration, &file);
    file.Save(File("calibration.xml"));
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

  // `devices --config config` into `run --record rec.igs.mha` for one whole loop of the
  // recording after run connected; returns what run recorded of `imageDevice`.
  Sequence RecordOneLoop(const std::string& config, const Sequence& served,
                         const std::string& imageDevice, std::set<double>* sentSpacings) {
    Process devices({"devices", "--config", config, "--port", "0"}, folder_ / "devices.txt");
    const std::uint16_t upstream = devices.Port();
    EXPECT_NE(upstream, 0) << devices.Errors();
    // A client of the server, as Slicer would be: what the wire carries.
    IgtlClientOptions options;
    options.port = upstream;
    IgtlClient client(options);
    client.Start();
    Process run({"run", "--upstream", "127.0.0.1:" + std::to_string(upstream), "--listen", "0",
                 "--calibration", File("calibration.xml"), "--record", File("rec.igs.mha")},
                folder_ / "run.txt");
    EXPECT_TRUE(WaitForText(run, "upstream connected")) << run.Errors();
    const auto end = std::chrono::steady_clock::now() +
                     milliseconds(static_cast<int>(1000 * LoopDuration_s(served)) + 500);
    while (std::chrono::steady_clock::now() < end) {
      const std::optional<Message> message = client.Pop(milliseconds(50));
      const auto* image = message ? std::get_if<ImageMessage>(&*message) : nullptr;
      if (image) sentSpacings->insert(image->spacing_mm.x());
    }
    client.Stop();
    run.Kill(SIGTERM);
    EXPECT_NE(run.Errors().find("stopped after"), std::string::npos) << run.Errors();
    EXPECT_EQ(run.Errors().find("geometry changed"), std::string::npos) << run.Errors();
    EXPECT_EQ(run.Errors().find("not recorded"), std::string::npos) << run.Errors();
    EXPECT_FALSE(fs::exists(File("rec_" + imageDevice + "_2.igs.mha")));
    return ReadSequence(File("rec_" + imageDevice + ".igs.mha"));
  }

  fs::path folder_;
};

// A probe turning a little every frame over a fixed reference, 40 frames of 40x30 pixels at
// 20 Hz, each frame's pixels its index.
Sequence TurningProbe() {
  ImageGeometry geometry;
  geometry.width = 40;
  geometry.height = 30;
  Sequence sequence(geometry);
  Eigen::Matrix4d referenceToTracker = Eigen::Matrix4d::Identity();
  referenceToTracker.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0, 1).normalized()).toRotationMatrix();
  referenceToTracker.topRightCorner<3, 1>() << 250.0, 80.0, -40.0;
  for (int k = 0; k < 40; ++k) {
    Eigen::Matrix4d probeToTracker = Eigen::Matrix4d::Identity();
    probeToTracker.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
    probeToTracker.topRightCorner<3, 1>() << 260.0 + 0.5 * k, 16.0, -9.0;
    SequenceFrame frame;
    frame.timestamp_s = 100.0 + 0.05 * k;
    frame.transforms.push_back({"ProbeToTracker", probeToTracker, TransformStatus::kOk});
    frame.transforms.push_back({"ReferenceToTracker", referenceToTracker, TransformStatus::kOk});
    frame.imageStatus = ImageStatus::kOk;
    const std::vector<std::uint8_t> pixels(geometry.FrameBytes(), std::uint8_t(k));
    sequence.AddFrame(frame, pixels.data());
  }
  return sequence;
}

// PlusServer's N-wire device set, shrunk to what this test needs, over `sequenceFile`.
std::string TurningProbeDeviceSet(const std::string& sequenceFile) {
  return R"(<PlusConfiguration version="2.1">
  <DataCollection StartupDelaySec="1.0">
    <Device Id="TrackedVideoDevice" Type="SavedDataSource" SequenceFile=")" +
         sequenceFile + R"(" UseData="IMAGE_AND_TRANSFORM" RepeatEnabled="TRUE"/>
  </DataCollection>
  <PlusOpenIGTLinkServer ListeningPort="18944" SendValidTransformsOnly="true"
                         OutputChannelId="TrackedVideoStream">
    <DefaultClientInfo>
      <MessageTypes><Message Type="IMAGE"/><Message Type="TRANSFORM"/></MessageTypes>
      <TransformNames><Transform Name="ProbeToReference"/></TransformNames>
      <ImageNames><Image Name="Image" EmbeddedTransformToFrame="Reference"/></ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>
  <CoordinateDefinitions>
    <Transform From="Image" To="Probe"
      Matrix="0 0.08 0 11  -0.08 0 0 50  0 0 0.08 0  0 0 0 1"/>
  </CoordinateDefinitions>
</PlusConfiguration>
)";
}

TEST_F(UpstreamCli, RunRecordsEveryImageOfAStreamWhoseSpacingJittersAsPlusServersDoes) {
  const Sequence served = TurningProbe();
  WriteSequence(File("probe.igs.mha"), served);
  std::ofstream(File("set.xml")) << TurningProbeDeviceSet("probe.igs.mha");
  std::set<double> sent;
  const Sequence recorded = RecordOneLoop(File("set.xml"), served, "Image_Reference", &sent);
  EXPECT_GT(sent.size(), 1u) << "devices sends a spacing that differs from frame to frame";
  EXPECT_GE(recorded.frameCount(), served.frameCount());
  std::set<int> frames;
  for (std::size_t k = 0; k < recorded.frameCount(); ++k) frames.insert(recorded.FramePixels(k)[0]);
  EXPECT_EQ(frames.size(), served.frameCount()) << "every frame of the loop is in the recording";
  EXPECT_TRUE(NearlyEqual(recorded.geometry().spacing, Eigen::Vector3d::Constant(0.08)))
      << recorded.geometry().spacing.transpose();
}

// PLUS's own recording and device set, as PlusServer would serve them: every Image_Reference
// frame ends in `run`'s recording (before the recorder compared geometry with a tolerance it
// kept one frame of ~55 from a real PlusServer).
TEST_F(UpstreamCli, RunRecordsEveryImageOfPlusNwirePhantomServedAsPlusServerServesIt) {
  EMTRUST_REQUIRE_PLUS_DATA(config, "PlusDeviceSet_Server_Sim_NwirePhantom.xml");
  EMTRUST_REQUIRE_PLUS_DATA(recording, "fCal_Test_Calibration_3NWires.igs.mha");
  const Sequence served = ReadSequence(recording);
  std::set<double> sent;
  const Sequence recorded = RecordOneLoop(config, served, "Image_Reference", &sent);
  const std::set<std::size_t> servedFrames = FrameHashes(served);
  const std::set<std::size_t> recordedFrames = FrameHashes(recorded);
  std::size_t missing = 0;
  for (const std::size_t frame : servedFrames) missing += recordedFrames.count(frame) == 0;
  std::printf(
      "N-wire phantom: %zu Image_Reference frames recorded, %zu distinct of %zu served "
      "(%zu missing); %zu distinct spacings sent\n",
      recorded.frameCount(), recordedFrames.size(), servedFrames.size(), missing, sent.size());
  EXPECT_EQ(missing, 0u);
  EXPECT_GT(sent.size(), 1u);
  EXPECT_TRUE(NearlyEqual(recorded.geometry().spacing, Eigen::Vector3d::Constant(0.08)))
      << recorded.geometry().spacing.transpose();
}

// Who adds the device time offsets, said in run's start-up lines: the calibration's EM offset is
// added by default (with a warning that a PlusServer may have applied it already), and not when
// the upstream's device set says its timestamps are corrected.
TEST_F(UpstreamCli, RunSaysWhoAppliesEachDeviceOffset) {
  PlusConfiguration calibration = PlusConfiguration::Load(File("calibration.xml"));
  calibration.SetDeviceTimeOffset_s("EmTrackerDevice", -0.035);
  calibration.Save(File("offsets.xml"));
  std::ofstream(File("upstream.xml"))
      << R"(<PlusConfiguration version="2.1"><DataCollection>)"
      << R"(<Device Id="EmTrackerDevice" Type="Ascension3DG" LocalTimeOffsetSec="-0.035"/>)"
      << R"(</DataCollection></PlusConfiguration>)";
  // Nothing listens upstream: run keeps reconnecting, its start-up lines are out already.
  const std::vector<std::string> base = {"run", "--upstream",    "127.0.0.1:9",      "--listen",
                                         "0",   "--calibration", File("offsets.xml")};
  {
    Process run(base, folder_ / "raw.txt");
    EXPECT_TRUE(WaitForText(run, "EmTrackerDevice offset -0.035 s (applied here)")) << run.Errors();
    EXPECT_NE(run.Errors().find("--upstream-timing raw|corrected"), std::string::npos)
        << run.Errors();
    run.Kill(SIGTERM);
  }
  std::vector<std::string> corrected = base;
  corrected.insert(corrected.end(), {"--upstream-config", File("upstream.xml")});
  Process run(corrected, folder_ / "corrected.txt");
  EXPECT_TRUE(WaitForText(run, "EmTrackerDevice offset -0.035 s (applied upstream)"))
      << run.Errors();
  EXPECT_EQ(run.Errors().find("warning"), std::string::npos) << run.Errors();
  run.Kill(SIGTERM);
}

}  // namespace
}  // namespace emtrust
