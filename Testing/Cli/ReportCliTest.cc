// The main job's chain as a user runs it (scripts/demo.sh, shortened): `emtrust devices` running
// the simulator's paper protocol with its truth recorded, `emtrust run` bridging it, and
// `emtrust report` as the downstream client writing the report folder. Real binaries, loopback,
// port 0, bounded waits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ChildProcess.h"
#include "IO/Sequence/SequenceReader.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using Process = testing::ChildProcess;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_report_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    Process simulate({"simulate", "--scenario", "handeye-calibration", "--no-images", "--output",
                      File("h.igs.mha"), "--truth-calibration", File("t.xml")},
                     folder_ / "simulate.txt");
    ASSERT_EQ(simulate.Wait(), 0) << simulate.Errors();
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }
  static nlohmann::json ReadJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in, nullptr, false);
  }

  fs::path folder_;
};

TEST_F(ReportCli, TheChainOnTheSimulatorGivesAReportFolderJudgedAgainstTheTruth) {
  Process devices({"devices", "--config", EMTRUST_SIMULATOR_CONFIG, "--scenario", "paper-protocol",
                   "--seed", "2", "--port", "0", "--truth", File("truth.igs.mha")},
                  folder_ / "devices.txt");
  // The device set's two servers: tracking and B-scans, and the laparoscope's video.
  const std::vector<std::uint16_t> ports = devices.Ports(2);
  ASSERT_EQ(ports.size(), 2u) << devices.Errors();
  Process run(
      {"run", "--upstream", "127.0.0.1:" + std::to_string(ports[0]), "--upstream",
       "127.0.0.1:" + std::to_string(ports[1]), "--listen", "0", "--calibration", File("t.xml")},
      folder_ / "run.txt");
  ASSERT_NE(run.Port(), 0) << run.Errors();
  Process report({"report", "--connect", "127.0.0.1:" + std::to_string(run.Port()), "--calibration",
                  File("t.xml"), "--truth", File("truth.igs.mha"), "--duration", "10", "--output",
                  File("report")},
                 folder_ / "report.txt");
  ASSERT_EQ(report.Wait(), 0) << report.Errors();

  const nlohmann::json summary = ReadJson(folder_ / "report" / "summary.json");
  ASSERT_TRUE(summary.is_object());
  EXPECT_GT(summary["States"]["OK"].get<long>(), 100);
  EXPECT_GT(summary["States"]["DISTORTED"].get<long>(), 0) << "the plate's stations";
  ASSERT_TRUE(summary["Table"].is_array()) << "no sample was joined with its truth";
  EXPECT_EQ(summary["Table"].back()["Distortion"], "overall");
  EXPECT_GT(summary["Table"].back()["Samples"].get<long>(), 100);
  const cv::Mat plot = cv::imread(File("report/distrust.png"));
  EXPECT_EQ(plot.cols, 1600);
  const cv::Mat ok = cv::imread(File("report/overlay-ok.png"));
  EXPECT_EQ(ok.cols, 720) << "an OK overlay snapshot, 720x576 as the simulator's laparoscope";
  EXPECT_TRUE(fs::exists(folder_ / "report" / "results.csv"));
  EXPECT_TRUE(fs::exists(folder_ / "report" / "summary.md"));
  // Table 2 for the run: each criterion's samples add up to the table's, and roc.png is drawn.
  const long samples = summary["Table"].back()["Samples"].get<long>();
  for (const char* criterion : {"2.5", "5", "7.5", "10"}) {
    const nlohmann::json& roc = summary["ROC"][criterion];
    ASSERT_TRUE(roc.is_object()) << criterion;
    EXPECT_EQ(roc["Positives"].get<long>() + roc["Negatives"].get<long>(), samples) << criterion;
  }
  EXPECT_EQ(cv::imread(File("report/roc.png")).cols, 1120);
  // The front page: its path said, Tables 1 and 2 beside the paper's, the plots and snapshots in.
  EXPECT_NE(report.Errors().find(File("report/report.html")), std::string::npos) << report.Errors();
  std::ifstream in(folder_ / "report" / "report.html");
  const std::string page{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  for (const char* part : {"Table 1 — Detection", "Table 2 — Receiver operating",
                           "Feuerstein et al. 2008, Table 2", "<h3>Distrust over time</h3>",
                           "<h3>ROC curves", "<h3>Overlay, OK</h3>", "Choosing a threshold"}) {
    EXPECT_NE(page.find(part), std::string::npos) << part;
  }

  devices.Kill(SIGTERM);
  const Sequence truth = ReadSequence(File("truth.igs.mha"));
  EXPECT_GT(truth.frames().size(), 400u) << "40 Hz EM samples for the 10 s and more";
  EXPECT_NE(FindTransform(truth.frames().front(), "TipTrueToTracker"), nullptr);
  EXPECT_NE(FindField(truth.frames().front().fields, "Distortion"), nullptr);
}

TEST_F(ReportCli, TruthIsRefusedForARecordingWhichHasNone) {
  Process devices(
      {"devices", "--replay", File("h.igs.mha"), "--port", "0", "--truth", File("truth.igs.mha")},
      folder_ / "devices.txt");
  EXPECT_EQ(devices.Wait(), 1);
  EXPECT_EQ(devices.Errors().find("listening"), std::string::npos) << "refused before listening";
  EXPECT_NE(devices.Errors().find("--truth"), std::string::npos) << devices.Errors();
  EXPECT_NE(devices.Errors().find("simulator"), std::string::npos) << devices.Errors();
}

TEST_F(ReportCli, ABadBridgeAddressIsOneLineNamingTheOption) {
  Process report(
      {"report", "--connect", "nohost", "--calibration", File("t.xml"), "--output", File("report")},
      folder_ / "report.txt");
  EXPECT_EQ(report.Wait(), 1);
  EXPECT_NE(report.Errors().find("--connect"), std::string::npos) << report.Errors();
}

}  // namespace
}  // namespace emtrust
