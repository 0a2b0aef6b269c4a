// The report page (Report/HtmlReport.h) on hand-made summaries: text escaped, numbers as stated,
// the paper's tables beside ours, optional parts left out with a word why, figures embedded and
// nothing fetched from elsewhere, bad summaries refused naming the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "Core/Geometry/InputError.h"
#include "Report/Base64.h"
#include "Report/DetectionJson.h"
#include "Report/HtmlReport.h"
#include "Report/ThresholdSentence.h"

namespace emtrust {
namespace {

using nlohmann::json;

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

json DetectionRows(double truePositive) {
  return {{"Samples", 400},          {"TruePositive", truePositive},
          {"FalsePositive", 0.1},    {"TrueNegative", 0.4},
          {"FalseNegative", 0.1},    {"Correct", truePositive + 0.4},
          {"TipErrorRms_mm", 3.456}, {"TipRedundErrorRms_mm", nullptr}};
}

json RocRow(double auc, double jMax) {
  return {{"Positives", 84}, {"Negatives", 506},     {"AUC", auc},
          {"Jmax", jMax},    {"Threshold", 11.3449}, {"TPR", 0.7375},
          {"SPC", 0.6625},   {"FPmin", 0.84},        {"FNmax", nullptr}};
}

// The layout `emtrust evaluate` writes, with a name that needs escaping.
json FullSummary() {
  json s;
  s["Recordings"] = {"a<b>&'\".igs.mha"};
  s["Samples"] = 400;
  s["DistrustThreshold"] = 20.0;
  s["Detection"] = {{"ErrorLimit_mm", 2.0},
                    {"Unknown", 3},
                    {"Calibrated",
                     {{"none", DetectionRows(0.4)},
                      {"rod<1>", DetectionRows(0.3)},
                      {"overall", DetectionRows(0.35)}}},
                    {"GivenThreshold", 9.5},
                    {"Given", {{"overall", DetectionRows(0.45)}}}};
  s["ROC"] = {{"5", RocRow(0.74, 0.39)},
              {"10", {{"Positives", 0}, {"Negatives", 590}, {"AUC", nullptr}, {"Jmax", nullptr}}}};
  s["ROCByDistrust"] = {{"paper", {{"5", RocRow(0.74, 0.39)}}},
                        {"better <one>", {{"5", RocRow(0.9, 0.5)}}}};
  const json stats = {{"Samples", 207}, {"Min", 0.11}, {"Mean", 2.674},
                      {"SD", 1.38},     {"RMS", 3.0},  {"Max", 7.57}};
  s["Overlay"] = {{"Undistorted", {{"ProjectedEMT", stats}, {"MyEstimator", stats}}},
                  {"Distorted", {{"VisionCorrection", stats}}}};
  return s;
}

HtmlReportInput Input(const json& summary) {
  HtmlReportInput input;
  input.title = "Evaluation of <run> & co";
  input.date = "2026-12-18 01:46 UTC";
  input.summary = summary;
  return input;
}

TEST(Base64, KnownVectorsOfRfc4648) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(ThresholdSentence, SaysWhatIsCaughtAndWhatIsFalselyFlagged) {
  EXPECT_EQ(ThresholdSentence(11.3449, 0.7375, 0.3375, 5.0),
            "At δ = 11.34 the distrust catches 74 % of the tip errors over 5 mm and raises false "
            "alarms on 34 % of the other samples.");
  EXPECT_EQ(ThresholdSentence(6.26, 0.91, 0.67, 2.5),
            "At δ = 6.26 the distrust catches 91 % of the tip errors over 2.5 mm and raises false "
            "alarms on 67 % of the other samples.");
  EXPECT_EQ(ThresholdSentence(11.0, std::nan(""), 0.1, 5.0), "") << "no errors to catch";
}

TEST(DetectionJson, SharesOfEachRowAndOverall) {
  DetectionTable table(2.0);
  table.Add("none", false, 1.0, 1.0);   // true negative
  table.Add("none", true, 3.0, 1.0);    // true positive
  table.Add("static", true, 1.0, 1.0);  // false positive
  const json rows = DetectionJson(table);
  EXPECT_EQ(rows["none"]["Samples"], 2);
  EXPECT_DOUBLE_EQ(rows["none"]["TruePositive"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(rows["static"]["FalsePositive"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(rows["overall"]["Correct"].get<double>(), 2.0 / 3.0);
  EXPECT_NEAR(rows["overall"]["TipErrorRms_mm"].get<double>(), std::sqrt(11.0 / 3.0), 1e-12);
}

TEST(HtmlReport, EscapesTextAndPrintsNumbersAsStated) {
  const std::string html = HtmlReport(Input(FullSummary()));
  EXPECT_TRUE(Has(html, "a&lt;b&gt;&amp;&#39;&quot;.igs.mha"));
  EXPECT_TRUE(Has(html, "Evaluation of &lt;run&gt; &amp; co"));
  EXPECT_TRUE(Has(html, "rod&lt;1&gt;"));
  EXPECT_TRUE(Has(html, "better &lt;one&gt;"));
  EXPECT_FALSE(Has(html, "<run>") || Has(html, "<one>") || Has(html, "a<b>"));
  // Shares with one decimal, millimetres and thresholds with two, undefined as a dash.
  EXPECT_TRUE(Has(html, "<td>35.0 %</td>"));
  EXPECT_TRUE(Has(html, "<td>3.46</td><td>–</td>")) << "tip RMS raw, corrected unknown";
  EXPECT_TRUE(Has(html, "<td>11.34</td>"));
  EXPECT_TRUE(Has(html, "<td>2.67</td>")) << "overlay mean 2.674 mm";
  EXPECT_TRUE(Has(html, "δ = 20.00 (calibrated), δ = 9.50 (given)"));
  EXPECT_TRUE(Has(html, "400 with ground truth; 3 UNKNOWN left out"));
  // The sentences a threshold is chosen by: the J_max point, the calibrated threshold (TPR =
  // 0.35 / (0.35 + 0.1), FPR = 0.1 / (0.1 + 0.4)), and a criterion with one class only.
  EXPECT_TRUE(Has(html,
                  "At δ = 11.34 the distrust catches 74 % of the tip errors over 5 mm and "
                  "raises false alarms on 34 % of the other samples."));
  EXPECT_TRUE(Has(html,
                  "At δ = 20.00 the distrust catches 78 % of the tip errors over 2 mm and "
                  "raises false alarms on 20 % of the other samples."));
  EXPECT_TRUE(Has(html, "For tip errors over 10 mm there is nothing to choose"));
  // Rows in the reader's order: 5 mm before 10 mm, none before the rest, overall last.
  EXPECT_LT(html.find("≥ 5 mm"), html.find("≥ 10 mm"));
  EXPECT_LT(html.find(">none<"), html.find("rod&lt;1&gt;"));
  EXPECT_LT(html.find("rod&lt;1&gt;"), html.find(">overall<"));
}

TEST(HtmlReport, SetsThePapersTablesBesideOursAndShowsTheBetterDistrust) {
  const std::string html = HtmlReport(Input(FullSummary()));
  EXPECT_TRUE(Has(html, "Feuerstein et al. 2008, Table 1"));
  EXPECT_TRUE(Has(html, "<td>85.4 %</td>")) << "the paper's average correct share";
  EXPECT_TRUE(Has(html, "<td>27.75</td>")) << "the paper's δ_thresh at 10 mm";
  EXPECT_TRUE(Has(html, "<td>39.84</td>")) << "the paper's distorted EMT maximum";
  EXPECT_TRUE(Has(html, "Vision-based correction"));
  EXPECT_TRUE(Has(html, "MyEstimator")) << "an estimator the paper did not have";
  EXPECT_TRUE(Has(html, "<td><b>0.90</b></td>")) << "the better distrust's AUC in bold";
  EXPECT_FALSE(Has(html, "<td><b>0.74</b></td>"));
  EXPECT_TRUE(Has(html, "Distrusts compared"));
}

// A summary whose bending calibration makes the tip's own distrust set the state.
json TipLeadingSummary() {
  json s = FullSummary();
  json errors = {{"Samples", 400},
                 {"TipToTracker", 6.0},
                 {"TipRedundToTracker", 3.0},
                 {"TipModelToTracker", 2.0},
                 {"TipFusedToTracker", 1.0},
                 {"FusedSamples", 120},
                 {"TipToTrackerWhereFused", 7.5},
                 {"TipShown", 4.25}};
  s["Estimators"] = {{"ErrorRms_mm", {{"none", errors}, {"overall", errors}}}};
  s["TipDetection"] = {{"Threshold_mm", 3.5},
                       {"SetsTheState", true},
                       {"Table", {{"none", DetectionRows(0.3)}, {"overall", DetectionRows(0.3)}}}};
  s["ROCByDistrust"]["TipDistrust_mm"] = {{"5", RocRow(0.99, 0.93)}};
  return s;
}

// Where the tip's own distrust sets the state, the front page says so and leads with it: its
// threshold sentences, Table 1 and the ROC table before δ's, which stay beside them.
TEST(HtmlReport, LeadsWithTheTipDistrustWhereItSetsTheState) {
  const std::string html = HtmlReport(Input(TipLeadingSummary()));
  EXPECT_TRUE(Has(html, "State set by")) << "the header's fact";
  EXPECT_TRUE(Has(html, "threshold 3.50 mm (bending calibration)"));
  EXPECT_TRUE(Has(html, "Shaft distrust threshold"));
  const std::size_t tipSentence = html.find("At a tip distrust of 3.50 mm");
  const std::size_t deltaSentence = html.find("At δ = 20.00 the distrust");
  ASSERT_NE(tipSentence, std::string::npos);
  ASSERT_NE(deltaSentence, std::string::npos) << "δ kept beside it";
  EXPECT_LT(tipSentence, deltaSentence);
  const std::size_t tipRoc = html.find("the tip's own distrust (it sets the state)");
  const std::size_t deltaRoc = html.find("δ (the paper's distrust)");
  ASSERT_NE(tipRoc, std::string::npos);
  ASSERT_NE(deltaRoc, std::string::npos);
  EXPECT_LT(tipRoc, deltaRoc);
  const std::size_t deltaTable = html.find("This evaluation, calibrated threshold δ");
  ASSERT_NE(deltaTable, std::string::npos);
  const std::size_t tipTable = html.find("which sets the state");
  ASSERT_NE(tipTable, std::string::npos);
  EXPECT_LT(tipTable, deltaTable) << "Table 1 of the tip distrust first";
  EXPECT_TRUE(Has(html, "<td>4.25</td>")) << "the tip shown";
  EXPECT_TRUE(Has(html, "<td>7.50</td>")) << "raw where fused";
}

// Without it (δ sets the state) the page is as before: δ's sentences only, no "State set by",
// the tip distrust's Table 1 with the estimators.
TEST(HtmlReport, LeadsWithDeltaWhereTheTipDistrustDoesNotSetTheState) {
  json summary = TipLeadingSummary();
  summary["TipDetection"]["SetsTheState"] = false;
  const std::string html = HtmlReport(Input(summary));
  EXPECT_FALSE(Has(html, "State set by"));
  EXPECT_TRUE(Has(html, "At δ = 20.00 the distrust"));
  EXPECT_FALSE(Has(html, "At a tip distrust of"))
      << "the threshold to choose is δ's: the tip distrust's stays in its own table";
  EXPECT_TRUE(Has(html, "the tip's own distrust at its")) << "that table, beside the estimators";
}

TEST(HtmlReport, LeavesOutWhatTheSummaryHasNotAndSaysWhy) {
  json summary = FullSummary();
  summary.erase("Overlay");
  summary.erase("ROCByDistrust");
  summary["Detection"].erase("Given");
  HtmlReportInput input = Input(summary);
  input.overlayAbsentReason = "No video <here>.";
  std::string html = HtmlReport(input);
  EXPECT_TRUE(Has(html, "No video &lt;here&gt;."));
  EXPECT_FALSE(Has(html, "given threshold"));
  EXPECT_FALSE(Has(html, "Distrusts compared"));
  EXPECT_FALSE(Has(html, "MyEstimator"));
  input.overlayAbsentReason.clear();
  EXPECT_TRUE(Has(HtmlReport(input), "overlay errors need a tracked laparoscope video"));
  // A live run without truth: only the threshold.
  html = HtmlReport(Input({{"DistrustThreshold", 5.0}}));
  EXPECT_TRUE(Has(html, "no detection table"));
  EXPECT_TRUE(Has(html, "no ROC"));
  EXPECT_FALSE(Has(html, "Choosing a threshold"));
  EXPECT_TRUE(Has(html, "Feuerstein et al. 2008")) << "the footer's reference";
}

TEST(HtmlReport, EmbedsItsFiguresAndFetchesNothing) {
  const std::filesystem::path png = std::filesystem::path(::testing::TempDir()) /
                                    ("emtrust_html_" + std::to_string(getpid()) + ".png");
  ASSERT_TRUE(cv::imwrite(png.string(), cv::Mat(6, 8, CV_8UC3, cv::Scalar(0, 114, 178))));
  std::ifstream in(png, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  HtmlReportInput input = Input(FullSummary());
  input.figures.push_back({"ROC", png.string(), "curves", FigurePlace::kRoc});
  input.figures.push_back({"Snapshot", png.string(), "an overlay", FigurePlace::kEnd});
  const std::string html = HtmlReport(input);
  EXPECT_TRUE(Has(html, "src=\"data:image/png;base64," + Base64(bytes) + "\""));
  EXPECT_LT(html.find("<h3>ROC</h3>"), html.find("Table 3")) << "under Table 2";
  EXPECT_GT(html.find("<h3>Snapshot</h3>"), html.find("Table 3")) << "at the end";
  // Self-contained: no script, no stylesheet or link, every source a data: URI.
  EXPECT_FALSE(Has(html, "<script") || Has(html, "<link") || Has(html, "href="));
  EXPECT_FALSE(Has(html, "http://") || Has(html, "https://") || Has(html, "url("));
  // Every source a data: URI (std::regex would overflow its stack on a long one).
  int sources = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos;
       at = html.find("src=\"", at + 1), ++sources) {
    EXPECT_EQ(html.compare(at + 5, 22, "data:image/png;base64,"), 0) << html.substr(at, 80);
  }
  EXPECT_EQ(sources, 2);
  std::filesystem::remove(png);
  try {
    HtmlReport(input);
    FAIL() << "a missing figure must be refused";
  } catch (const std::runtime_error& error) {
    EXPECT_TRUE(Has(error.what(), png.string())) << error.what();
  }
}

TEST(HtmlReport, ASummaryOfTheWrongShapeIsRefusedNamingTheField) {
  json summary = FullSummary();
  summary["ROC"]["5"]["AUC"] = "high";
  try {
    HtmlReport(Input(summary));
    FAIL() << "a text AUC must be refused";
  } catch (const InputError& error) {
    EXPECT_TRUE(Has(error.what(), "ROC.5.AUC")) << error.what();
    EXPECT_TRUE(Has(error.what(), "a number")) << error.what();
  }
  summary = FullSummary();
  summary["Detection"].erase("GivenThreshold");
  EXPECT_THROW(HtmlReport(Input(summary)), InputError) << "Given without its threshold";
  summary = FullSummary();
  summary["Overlay"]["Distorted"] = 3;
  EXPECT_THROW(HtmlReport(Input(summary)), InputError);
  EXPECT_THROW(HtmlReport(Input(json::array())), InputError);
}

}  // namespace
}  // namespace emtrust
