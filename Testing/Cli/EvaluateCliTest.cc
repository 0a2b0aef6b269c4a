// `emtrust evaluate` as a user runs it: the real binary on a simulated recording with its truth
// — every file written, the ROC consistent with its own counts, the detection table the one
// `emtrust detect` gives (the same code) — and its refusals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "CommandRun.h"
#include "IO/Sequence/SequenceWriter.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::JsonNumber;
using testing::RunEmtrust;

class EvaluateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("emtrust_evaluate_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    int code = 0;
    const std::string out =
        RunEmtrust("simulate --scenario freehand --duration 30 --no-images --seed 4 --output " +
                       File("f.igs.mha") + " --truth-calibration " + File("t.xml"),
                   &code);
    ASSERT_EQ(code, 0) << out;
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }
  static std::string File(const std::string& name) { return (folder_ / name).string(); }
  static fs::path folder_;
};
fs::path EvaluateCli::folder_;

// The JSON on the last line of the output.
nlohmann::json LastJson(const std::string& output) {
  const std::size_t start = output.rfind("\n{");
  return nlohmann::json::parse(output.substr(start == std::string::npos ? 0 : start + 1));
}

TEST_F(EvaluateCli, WritesTheTablesAndPlotsAndAgreesWithDetect) {
  int code = 0;
  // detect judges against the simulator's truth: so does this evaluation.
  const std::string out =
      RunEmtrust("evaluate " + File("f.igs.mha") + " --calibration " + File("t.xml") +
                     " --output " + File("eval") + " --threshold 5 --ground-truth simulator --json",
                 &code);
  ASSERT_EQ(code, 0) << out;
  for (const char* name :
       {"detection.csv", "roc.csv", "roc-curves.csv", "roc.png", "summary.json"}) {
    EXPECT_GT(fs::file_size(folder_ / "eval" / name), 0u) << name;
  }
  EXPECT_NE(out.find("Table 2"), std::string::npos) << out;
  // The plot shows the first criterion's curve in its colour (BGR 178 114 0).
  const cv::Mat plot = cv::imread((folder_ / "eval" / "roc.png").string());
  ASSERT_FALSE(plot.empty());
  int curvePixels = 0;
  for (int y = 0; y < plot.rows; ++y) {
    for (int x = 0; x < plot.cols; ++x)
      curvePixels += plot.at<cv::Vec3b>(y, x) == cv::Vec3b(178, 114, 0);
  }
  EXPECT_GT(curvePixels, 300);
  const nlohmann::json summary = LastJson(out);
  const double samples = summary["Samples"].get<double>();
  ASSERT_GT(samples, 500);
  for (const char* criterion : {"2.5", "5", "7.5", "10"}) {
    const nlohmann::json& roc = summary["ROC"][criterion];
    EXPECT_EQ(roc["Positives"].get<double>() + roc["Negatives"].get<double>(), samples)
        << criterion;
    if (roc["AUC"].is_null()) continue;  // one class only at this criterion
    EXPECT_GE(roc["AUC"].get<double>(), 0.0);
    EXPECT_LE(roc["AUC"].get<double>(), 1.0);
    EXPECT_GE(roc["Jmax"].get<double>(), 0.0);
    EXPECT_NEAR(roc["Jmax"].get<double>(),
                roc["TPR"].get<double>() + roc["SPC"].get<double>() - 1.0, 1e-12);
  }
  // The detection table at the calibrated threshold is detect's, number for number.
  const std::string detect =
      RunEmtrust("detect " + File("f.igs.mha") + " --calibration " + File("t.xml") + " --output " +
                     File("d.csv") + " --json",
                 &code);
  ASSERT_EQ(code, 0) << detect;
  const nlohmann::json& all = summary["Detection"]["Calibrated"]["overall"];
  const std::string detectJson = detect.substr(detect.rfind('{'));
  for (const char* key : {"TruePositive", "FalsePositive", "TrueNegative", "FalseNegative"}) {
    EXPECT_NEAR(all[key].get<double>(), JsonNumber(detectJson, key), 1e-12) << key;
  }
  EXPECT_TRUE(summary["Detection"].contains("Given"));
  EXPECT_EQ(summary["GroundTruth"]["Simulator"].get<double>(), samples);
  EXPECT_EQ(summary["GroundTruth"]["TipBody"].get<double>(), 0.0);
  // Each distrust's ROC, δ's the same as Table 2's.
  for (const char* key : {"Distrust", "DistrustTranslation_mm", "DistrustRotation_deg"}) {
    ASSERT_TRUE(summary["ROCByDistrust"].contains(key)) << key;
  }
  EXPECT_EQ(summary["ROCByDistrust"]["Distrust"], summary["ROC"]);
  EXPECT_NE(summary["ROCByDistrust"]["DistrustRotation_deg"], summary["ROC"]);
  const cv::Mat panels = cv::imread((folder_ / "eval" / "roc-distrusts.png").string());
  EXPECT_EQ(panels.cols, 3 * plot.cols);
  EXPECT_EQ(panels.rows, plot.rows);
}

// The paper's ground truth, the optical tip body, differs from the simulator's exact tip by
// the tip body's optical noise only (0.4 mm per body, and 0.12° on its ~35 mm lever): each
// sample's error moves by at most that difference, so the RMS errors differ by at most its RMS.
TEST_F(EvaluateCli, TheTipBodyIsTheTruthWhereTheCalibrationKnowsIt) {
  int code = 0;
  const nlohmann::json body =
      LastJson(RunEmtrust("evaluate " + File("f.igs.mha") + " --calibration " + File("t.xml") +
                              " --output " + File("eval_body") + " --json",
                          &code));
  ASSERT_EQ(code, 0);
  const nlohmann::json exact = LastJson(
      RunEmtrust("evaluate " + File("f.igs.mha") + " --calibration " + File("t.xml") +
                     " --output " + File("eval_exact") + " --ground-truth simulator --json",
                 &code));
  ASSERT_EQ(code, 0);
  EXPECT_GT(body["GroundTruth"]["TipBody"].get<double>(), 0.95 * body["Samples"].get<double>());
  const nlohmann::json& a = body["Detection"]["Calibrated"]["overall"];
  const nlohmann::json& b = exact["Detection"]["Calibrated"]["overall"];
  EXPECT_NEAR(a["TipErrorRms_mm"].get<double>(), b["TipErrorRms_mm"].get<double>(), 0.6);
  EXPECT_NEAR(a["TipRedundErrorRms_mm"].get<double>(), b["TipRedundErrorRms_mm"].get<double>(),
              0.6);
  // Asked for the tip body without TipToTipBody in the calibration: refused, saying how to get it.
  std::ifstream in(File("t.xml"));
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t start = xml.find("<Transform From=\"Tip\" To=\"TipBody\"");
  ASSERT_NE(start, std::string::npos) << xml;
  xml.erase(start, xml.find("/>", start) + 2 - start);
  std::ofstream(File("no_body.xml")) << xml;
  const std::string refused =
      RunEmtrust("evaluate " + File("f.igs.mha") + " --calibration " + File("no_body.xml") +
                     " --output " + File("x") + " --ground-truth tipbody",
                 &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(refused.find("emtrust calibrate tipbody"), std::string::npos) << refused;
  EXPECT_NE(refused.find("the calibration has no TipToTipBody"), std::string::npos) << refused;
}

TEST_F(EvaluateCli, ARecordingWithoutGroundTruthIsRefusedWithWhatItHolds) {
  Sequence bare{ImageGeometry{}};
  for (int k = 0; k < 3; ++k) {
    SequenceFrame frame;
    frame.timestamp_s = k * 0.025;
    frame.transforms.push_back(
        {"ShaftToEmTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
    frame.transforms.push_back(
        {"TipToEmTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
    bare.AddFrame(frame, nullptr);
  }
  WriteSequence(File("bare.igs.mha"), bare);
  int code = 0;
  const std::string out = RunEmtrust("evaluate " + File("bare.igs.mha") + " --calibration " +
                                         File("t.xml") + " --output " + File("none"),
                                     &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(out.find("TipTrueToTracker"), std::string::npos) << out;
  EXPECT_NE(out.find("ShaftToEmTracker"), std::string::npos) << "it lists what it holds: " << out;
  const std::string bad =
      RunEmtrust("evaluate " + File("f.igs.mha") + " --calibration " + File("t.xml") +
                     " --output " + File("x") + " --criteria 2.5,x",
                 &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(bad.find("--criteria"), std::string::npos) << bad;
}

}  // namespace
}  // namespace emtrust
