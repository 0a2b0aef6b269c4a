// The report of a bridge run, piece by piece: the status JSON read back, the log of what the
// bridge published, the simulator's truth on the bridge's time base, Table 1 against it, and the
// folder written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "Core/Geometry/InputError.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"
#include "Report/ReportFolder.h"

namespace emtrust {
namespace {

TEST(TrustStatus, WhatTheBridgeWritesReadsBack) {
  std::string error;
  const std::optional<TrustStatus> status = ParseTrustStatus(
      TrustStatusJson(1797299534.25, TrustState::kDistorted, {6.5, 2.25, 0.5}, "a \"quoted\"\n"),
      &error);
  ASSERT_TRUE(status) << error;
  EXPECT_NEAR(status->time_s, 1797299534.25, 1e-6);
  EXPECT_EQ(status->state, TrustState::kDistorted);
  EXPECT_EQ(status->distrust, 6.5);
  EXPECT_EQ(status->translation_mm, 2.25);
  EXPECT_EQ(status->rotation_deg, 0.5);
  EXPECT_EQ(status->reason, "a \"quoted\"\n");
  const std::optional<TrustStatus> unknown =
      ParseTrustStatus(TrustStatusJson(2.0, TrustState::kUnknown, {}, "silent"), &error);
  ASSERT_TRUE(unknown) << error;
  EXPECT_TRUE(std::isnan(unknown->distrust));
  EXPECT_TRUE(std::isnan(unknown->tipDistrust_mm)) << "null without a bending calibration";
  const std::optional<TrustStatus> withTip = ParseTrustStatus(
      TrustStatusJson(3.0, TrustState::kCorrected, {6.5, 2.25, 0.5, 3.5, 0.75}, ""), &error);
  ASSERT_TRUE(withTip) << error;
  EXPECT_EQ(withTip->tipDistrust_mm, 3.5);
  EXPECT_EQ(withTip->tipFusedSigma_mm, 0.75);
  // A status of an older bridge, without the field, reads as not known.
  const std::optional<TrustStatus> older = ParseTrustStatus(
      R"({"Timestamp": 1, "State": "OK", "Distrust": 1, "DistrustTranslation_mm": 1,)"
      R"( "DistrustRotation_deg": 0})",
      &error);
  ASSERT_TRUE(older) << error;
  EXPECT_TRUE(std::isnan(older->tipDistrust_mm));
}

TEST(TrustStatus, WhatIsNotAStatusIsRefusedNamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "one JSON object"},
      {"[1, 2]", "one JSON object"},
      {R"({"State": "OK", "Distrust": 1, "DistrustTranslation_mm": 1, "DistrustRotation_deg": 1})",
       "Timestamp"},
      {R"({"Timestamp": "now", "State": "OK"})", "Timestamp"},
      {R"({"Timestamp": 1, "State": "FINE", "Distrust": 1, "DistrustTranslation_mm": 1,
           "DistrustRotation_deg": 1})",
       "State"},
      {R"({"Timestamp": 1, "State": "OK", "Distrust": "high", "DistrustTranslation_mm": 1,
           "DistrustRotation_deg": 1})",
       "Distrust"},
  };
  for (const auto& [text, field] : cases) {
    std::string error;
    EXPECT_FALSE(ParseTrustStatus(text, &error)) << text;
    EXPECT_NE(error.find(field), std::string::npos) << text << " → " << error;
  }
}

// The messages of one update, as a downstream client receives them.
struct Bridge {
  ResultLog log;
  void Transform(const char* name, double time_s, const Eigen::Vector3d& position_mm) {
    Rigid3 pose = Rigid3::Identity();
    pose.translation() = position_mm;
    Add(TransformMessage{name, pose, time_s});
  }
  // `tipDistrust_mm`: an EM sample's with a bending calibration; NaN otherwise (a frame's).
  void Status(double time_s, TrustState state, double tipDistrust_mm = NAN) {
    Add(StringMessage{kStatusDeviceName, time_s,
                      TrustStatusJson(time_s, state, {1.0, 1.0, 0.0, tipDistrust_mm}, "")});
  }
  void Overlay(double time_s, std::uint8_t value) {
    ImageMessage image;
    image.deviceName = outputs::kOverlay;
    image.timestamp_s = time_s;
    image.format = PixelFormat::kRgb8;
    image.width = 4;
    image.height = 2;
    image.pixels.assign(24, value);
    Add(image);
  }
  void Add(const Message& message) {
    std::string error;
    EXPECT_TRUE(log.Add(message, &error)) << error;
  }
};

TEST(ResultLog, EachStatusKeepsTheTipItsUpdateShows) {
  Bridge bridge;
  bridge.Transform(outputs::kTipToTracker, 1.0, {1, 0, 0});
  bridge.Transform(outputs::kTipRedundToTracker, 1.0, {2, 0, 0});
  bridge.Status(1.0, TrustState::kOk);
  bridge.Transform(outputs::kTipToTracker, 1.025, {3, 0, 0});
  bridge.Transform(outputs::kTipRedundToTracker, 1.025, {4, 0, 0});
  bridge.Status(1.025, TrustState::kDistorted);
  bridge.Transform(outputs::kTipVisionToTracker, 1.03, {5, 0, 0});
  bridge.Status(1.03, TrustState::kCorrected);
  bridge.Status(1.05, TrustState::kUnknown);
  const std::vector<ResultRow>& rows = bridge.log.rows();
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].shownTip_mm->x(), 1.0) << "OK shows the raw tip";
  EXPECT_EQ(rows[1].tip_mm->x(), 3.0);
  EXPECT_EQ(rows[1].shownTip_mm->x(), 4.0) << "DISTORTED shows the redundancy-corrected tip";
  EXPECT_EQ(rows[2].shownTip_mm->x(), 5.0) << "CORRECTED shows the vision tip";
  EXPECT_FALSE(rows[3].tip_mm) << "UNKNOWN came without transforms; an older one is not it";
  EXPECT_FALSE(rows[3].shownTip_mm);
}

TEST(ResultLog, ASampleCorrectedByTheFusedTipShowsItAndAFramesCorrectionTheVisionTip) {
  Bridge bridge;
  bridge.Transform(outputs::kTipToTracker, 1.0, {1, 0, 0});
  bridge.Transform(outputs::kTipRedundToTracker, 1.0, {2, 0, 0});
  bridge.Transform(outputs::kTipModelToTracker, 1.0, {3, 0, 0});
  bridge.Transform(outputs::kTipFusedToTracker, 1.0, {4, 0, 0});
  bridge.Status(1.0, TrustState::kCorrected, 3.0);
  bridge.Transform(outputs::kTipVisionToTracker, 1.01, {5, 0, 0});
  bridge.Status(1.01, TrustState::kCorrected);
  const std::vector<ResultRow>& rows = bridge.log.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].correctedByFusion);
  EXPECT_EQ(rows[0].shownTip_mm->x(), 4.0);
  EXPECT_EQ(rows[0].redundTip_mm->x(), 2.0);
  EXPECT_EQ(rows[0].modelTip_mm->x(), 3.0);
  EXPECT_FALSE(rows[1].correctedByFusion);
  EXPECT_EQ(rows[1].shownTip_mm->x(), 5.0);
}

TEST(ResultLog, AnOverlayIsKeptForAStateOnlyOnceTheStateHasSettled) {
  Bridge bridge;
  bridge.Overlay(0.9, 5);  // before any status: drawn in a state not known here
  for (const TrustState s : {TrustState::kOk, TrustState::kUnknown}) {
    EXPECT_FALSE(bridge.log.snapshot(s));
  }
  bridge.Status(1.0, TrustState::kOk);
  bridge.Overlay(1.1, 10);  // 0.1 s into OK: a transition may still show
  EXPECT_FALSE(bridge.log.snapshot(TrustState::kOk));
  bridge.Status(1.2, TrustState::kOk);
  bridge.Overlay(1.25, 20);
  ASSERT_TRUE(bridge.log.snapshot(TrustState::kOk));
  EXPECT_EQ(bridge.log.snapshot(TrustState::kOk)->rgb[0], 20);
  bridge.Overlay(1.5, 30);
  EXPECT_EQ(bridge.log.snapshot(TrustState::kOk)->rgb[0], 20) << "the first settled one stays";
  bridge.Status(1.6, TrustState::kCorrected);
  bridge.Overlay(1.6, 40);  // the frame the correction announced
  ASSERT_TRUE(bridge.log.snapshot(TrustState::kCorrected));
  EXPECT_EQ(bridge.log.snapshot(TrustState::kCorrected)->rgb[0], 40);
  EXPECT_EQ(bridge.log.overlays(), 5u);
}

TEST(ResultLog, AGreyOverlayOrABadStatusIsRefusedWithItsName) {
  ResultLog log;
  std::string error;
  ImageMessage grey;
  grey.deviceName = outputs::kOverlay;
  grey.width = grey.height = 2;
  grey.pixels.assign(4, 0);
  EXPECT_FALSE(log.Add(grey, &error));
  EXPECT_NE(error.find("Overlay"), std::string::npos) << error;
  EXPECT_FALSE(log.Add(StringMessage{kStatusDeviceName, 0.0, "{"}, &error));
  EXPECT_NE(error.find("EMTrustStatus"), std::string::npos) << error;
  EXPECT_TRUE(log.Add(StringMessage{"SomethingElse", 0.0, "{"}, &error)) << "not ours: ignored";
}

Sequence TruthOf(const std::vector<std::pair<double, const char*>>& samples) {
  Sequence truth;
  for (const auto& [time_s, distortion] : samples) {
    SequenceFrame frame;
    frame.timestamp_s = time_s;
    Eigen::Matrix4d tip = Eigen::Matrix4d::Identity();
    tip(0, 3) = 100.0 * time_s;
    frame.transforms.push_back({"TipTrueToTracker", tip, TransformStatus::kOk});
    frame.fields.push_back({"Distortion", distortion});
    truth.AddFrame(std::move(frame));
  }
  return truth;
}

TEST(TruthTrack, SamplesAreFoundAtTheirTimePlusTheEmOffsetAndInterpolatedBetween) {
  const TruthTrack track(TruthOf({{10.0, "none"}, {10.025, "static"}}), -0.035, "truth");
  ASSERT_NE(track.SampleAt(9.965 + 5e-7), nullptr) << "the JSON keeps six decimals";
  EXPECT_EQ(track.SampleAt(9.99)->distortion, "static");
  EXPECT_EQ(track.SampleAt(9.98), nullptr);
  EXPECT_NEAR(track.TipAt(9.9775)->x(), 1001.25, 1e-9);
  EXPECT_FALSE(track.TipAt(9.9));
  EXPECT_FALSE(track.TipAt(10.0));
}

TEST(TruthTrack, AFrameWithoutTheTrueTipNamesTheFileAndTheTransform) {
  Sequence truth = TruthOf({{1.0, "none"}});
  truth.AddFrame(SequenceFrame{});
  try {
    TruthTrack(truth, 0.0, "truth.igs.mha");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("truth.igs.mha"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("TipTrueToTracker"), std::string::npos);
  }
}

// Four samples, one of each outcome at the paper's 2 mm, and two that do not count.
TEST(RunEvaluation, TableOneCountsEachOutcomeAgainstTheTruth) {
  const TruthTrack track(
      TruthOf({{1.0, "none"}, {2.0, "none"}, {3.0, "static"}, {4.0, "static"}, {5.0, "static"}}),
      0.0, "truth");
  Bridge bridge;
  const auto sample = [&](double t, double error_mm, TrustState state) {
    bridge.Transform(outputs::kTipToTracker, t, {100.0 * t + error_mm, 0, 0});
    bridge.Transform(outputs::kTipRedundToTracker, t, {100.0 * t + 0.5, 0, 0});
    bridge.Status(t, state);
  };
  sample(1.0, 1.0, TrustState::kOk);         // true negative
  sample(2.0, 3.0, TrustState::kOk);         // false negative
  sample(3.0, 3.0, TrustState::kDistorted);  // true positive
  sample(4.0, 1.0, TrustState::kDistorted);  // false positive
  sample(5.0, 9.0, TrustState::kUnknown);    // in no cell
  sample(6.0, 1.0, TrustState::kOk);         // no truth
  const RunEvaluation evaluation = EvaluateRun(bridge.log.rows(), &track);
  const DetectionRow overall = evaluation.table.Overall();
  EXPECT_EQ(overall.counts.truePositive, 1);
  EXPECT_EQ(overall.counts.falsePositive, 1);
  EXPECT_EQ(overall.counts.trueNegative, 1);
  EXPECT_EQ(overall.counts.falseNegative, 1);
  EXPECT_EQ(evaluation.samplesWithoutTruth, 1);
  EXPECT_EQ(evaluation.statusCounts[int(TrustState::kUnknown)], 1);
  ASSERT_EQ(evaluation.table.rows().size(), 2u);
  EXPECT_EQ(evaluation.table.rows()[1].distortion, "static");
  // Shown: raw when OK (1 and 3 mm), corrected when DISTORTED (0.5 mm twice).
  EXPECT_NEAR(overall.correctedError.rms(), std::sqrt((1.0 + 9.0 + 0.25 + 0.25) / 4.0), 1e-9);
  EXPECT_NEAR(overall.error.rms(), std::sqrt((1.0 + 9.0 + 9.0 + 1.0) / 4.0), 1e-9);
}

// With a bending calibration the samples CORRECTED by the fused tip are flagged ones in Table 1,
// and every estimate's error is kept with the tip's distrust for its ROC.
TEST(RunEvaluation, SamplesCorrectedByTheFusedTipAreFlaggedAndEveryEstimateIsJudged) {
  const TruthTrack track(TruthOf({{1.0, "static"}, {2.0, "static"}}), 0.0, "truth");
  Bridge bridge;
  const auto sample = [&](double t, double error_mm, TrustState state, double tipDistrust_mm) {
    bridge.Transform(outputs::kTipToTracker, t, {100.0 * t + error_mm, 0, 0});
    bridge.Transform(outputs::kTipRedundToTracker, t, {100.0 * t + 2.0, 0, 0});
    bridge.Transform(outputs::kTipModelToTracker, t, {100.0 * t + 1.0, 0, 0});
    bridge.Transform(outputs::kTipFusedToTracker, t, {100.0 * t + 0.5, 0, 0});
    bridge.Status(t, state, tipDistrust_mm);
  };
  sample(1.0, 6.0, TrustState::kCorrected, 5.5);  // true positive, shown: the fused tip
  sample(2.0, 0.5, TrustState::kOk, 0.1);         // true negative
  const RunEvaluation evaluation = EvaluateRun(bridge.log.rows(), &track);
  const DetectionRow overall = evaluation.table.Overall();
  EXPECT_EQ(overall.counts.truePositive, 1);
  EXPECT_EQ(overall.counts.trueNegative, 1);
  EXPECT_EQ(evaluation.visionAfter.count, 0) << "no frame was corrected";
  ASSERT_EQ(evaluation.scoredByTip.size(), 2u);
  const EstimatorTable::Row all = evaluation.estimators.Overall();
  EXPECT_NEAR(all.errors[EstimatorTable::kFused].rms(), 0.5, 1e-9);
  EXPECT_NEAR(all.errors[EstimatorTable::kModel].rms(), 1.0, 1e-9);
  EXPECT_NEAR(all.errors[EstimatorTable::kRedundancy].rms(), 2.0, 1e-9);
  EXPECT_EQ(all.errors[EstimatorTable::kFusedSigma].count, 0) << "the statuses state no σ";
}

// The fused tip's stated σ is kept beside its error, over the samples that have a fused tip.
TEST(EstimatorTable, KeepsTheFusedTipsStatedSigmaWhereItIsGiven) {
  EstimatorTable table;
  table.Add("static", {6.0, 2.0, 1.0, 0.5, 0.5, 0.3});
  table.Add("static", {4.0, 2.0, 1.0, 1.5, 1.5, 0.4});
  table.Add("static", {9.0, 8.0, 7.0, NAN, 9.0, NAN});  // no fused tip: no σ either
  const EstimatorTable::Row all = table.Overall();
  EXPECT_EQ(all.errors[EstimatorTable::kFusedSigma].count, 2);
  EXPECT_NEAR(all.errors[EstimatorTable::kFusedSigma].rms(), std::sqrt((0.09 + 0.16) / 2), 1e-12);
  EXPECT_NEAR(all.errors[EstimatorTable::kRawWhereFused].rms(), std::sqrt((36.0 + 16.0) / 2),
              1e-12);
  EXPECT_NEAR(table.ToJson()["overall"]["TipFusedSigma"].get<double>(), 0.3535533906, 1e-9);
}

// Where the tip's own distrust sets the state, the plot's line and threshold are its own, and
// δ is drawn in grey beside it.
TEST(ReportFolder, ThePlotLeadsWithTheTipDistrustWhereItSetsTheState) {
  Bridge bridge;
  for (int k = 0; k <= 20; ++k) {
    bridge.Status(1.0 + 0.05 * k, TrustState::kOk, k < 10 ? 1.0 : 6.0);
  }
  const RunEvaluation evaluation = EvaluateRun(bridge.log.rows(), nullptr);
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) /
                                       ("emtrust_report_tip_" + std::to_string(getpid()));
  DistrustPlotLimits limits{5.0, 2.0};
  limits.tipThreshold_mm = 3.0;
  WriteReportFolder(folder.string(), bridge.log, evaluation, limits);
  const cv::Mat plot = cv::imread((folder / "distrust.png").string());
  ASSERT_EQ(plot.cols, 1600);
  // The threshold's row (red), the tip distrust above it after the step (blue), δ of 1 on its
  // own axis (5 × lower than the tip's: its threshold 5 on the tip's 3 mm) in grey below it.
  int thresholdRow = -1;
  for (int y = 60; y < 520 && thresholdRow < 0; ++y) {
    int red = 0;
    for (int x = 90; x < 1510; ++x) red += plot.at<cv::Vec3b>(y, x) == cv::Vec3b(40, 40, 220);
    if (red > 1400) thresholdRow = y;
  }
  ASSERT_GE(thresholdRow, 0) << "no threshold line";
  int blueAbove = 0, greyBelow = 0;
  for (int y = 60; y < 520; ++y) {
    for (int x = 90; x < 1510; ++x) {
      const cv::Vec3b pixel = plot.at<cv::Vec3b>(y, x);
      blueAbove += y < thresholdRow - 3 && pixel[0] > 150 && pixel[1] < 160 && pixel[2] < 100;
      const bool grey = std::abs(pixel[0] - 160) < 20 && std::abs(pixel[1] - 150) < 20 &&
                        std::abs(pixel[2] - 150) < 20;
      greyBelow += y > thresholdRow + 3 && grey;
    }
  }
  EXPECT_GT(blueAbove, 300) << "the tip distrust of 6 mm above its 3 mm threshold";
  EXPECT_GT(greyBelow, 300) << "δ of 1, under its threshold of 5";
  std::ifstream page(folder / "report.html");
  const std::string html{std::istreambuf_iterator<char>(page), std::istreambuf_iterator<char>()};
  EXPECT_NE(html.find("own distrust, which sets the state, with its threshold"), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(ReportFolder, HoldsTheSnapshotsThePlotTheCsvAndTheSummaries) {
  Bridge bridge;
  bridge.Status(1.0, TrustState::kOk);
  bridge.Status(1.5, TrustState::kOk);
  bridge.Overlay(1.5, 77);
  const RunEvaluation evaluation = EvaluateRun(bridge.log.rows(), nullptr);
  const std::filesystem::path folder =
      std::filesystem::path(::testing::TempDir()) / ("emtrust_report_" + std::to_string(getpid()));
  const std::string summary =
      WriteReportFolder(folder.string(), bridge.log, evaluation, DistrustPlotLimits{5.0, 2.0});
  EXPECT_NE(summary.find("OK 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("No ground truth"), std::string::npos) << summary;
  const cv::Mat ok = cv::imread((folder / "overlay-ok.png").string());
  ASSERT_EQ(ok.cols, 4);
  EXPECT_EQ(ok.at<cv::Vec3b>(0, 0)[0], 77);
  EXPECT_FALSE(std::filesystem::exists(folder / "overlay-distorted.png"));
  const cv::Mat plot = cv::imread((folder / "distrust.png").string());
  ASSERT_EQ(plot.cols, 1600);
  // Inside the plot area (below the legend): the threshold across it (red, BGR 40 40 220) and
  // the two statuses' distrust between them (blue, 190 90 0, antialiased), not an empty frame.
  int threshold = 0;
  int distrust = 0;
  for (int y = 60; y < 520; ++y) {
    for (int x = 90; x < 1510; ++x) {
      const cv::Vec3b pixel = plot.at<cv::Vec3b>(y, x);
      threshold += pixel == cv::Vec3b(40, 40, 220);
      distrust += pixel[0] > 150 && pixel[1] < 160 && pixel[2] < 100;
    }
  }
  EXPECT_GT(threshold, 1400);
  EXPECT_GT(distrust, 500) << "a line from t = 1.0 s to 1.5 s, half the plot's 1420 px";
  for (const char* name : {"results.csv", "summary.md", "summary.json", "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(folder / name)) << name;
  }
  // The front page: the plot and the snapshot embedded, and why there are no tables.
  std::ifstream page(folder / "report.html");
  const std::string html{std::istreambuf_iterator<char>(page), std::istreambuf_iterator<char>()};
  EXPECT_NE(html.find("no detection table"), std::string::npos);
  EXPECT_NE(html.find("<h3>Distrust over time</h3>"), std::string::npos);
  EXPECT_NE(html.find("<h3>Overlay, OK</h3>"), std::string::npos);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace emtrust
