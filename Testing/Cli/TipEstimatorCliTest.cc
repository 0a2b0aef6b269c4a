// The bending model from end to end, as a user runs it: the simulator's bending sweep →
// `emtrust calibrate bending` (the model, then the tip distrust's noise and threshold on the same
// clean sweep) → `emtrust detect` and `emtrust evaluate` on a short paper-protocol recording,
// against the simulator's truth.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "CommandRun.h"
#include "IO/Config/CalibrationFile.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

using testing::JsonNumber;
using testing::RunEmtrust;

fs::path TempPath(const std::string& name) { return testing::TempPath("tipestimator", name); }

std::string RunOk(const std::string& arguments) {
  int exitCode = 0;
  const std::string out = RunEmtrust(arguments, &exitCode);
  EXPECT_EQ(exitCode, 0) << arguments << "\n" << out;
  return out;
}

class TipEstimatorCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RunOk("simulate --scenario bending-calibration --seed 2 --no-images --output " +
          Sweep().string() + " --truth-calibration " + Calibration().string());
    calibrateOutput_ =
        new std::string(RunOk("calibrate bending " + Sweep().string() + " --calibration " +
                              Calibration().string() + " --json"));
    RunOk("simulate --scenario paper-protocol --duration 120 --seed 3 --no-images --output " +
          Paper().string());
  }
  static void TearDownTestSuite() {
    for (const fs::path& path : {Sweep(), Calibration(), Paper()}) fs::remove(path);
    delete calibrateOutput_;
  }
  static fs::path Sweep() { return TempPath("sweep.igs.mha"); }
  static fs::path Calibration() { return TempPath("calib.xml"); }
  static fs::path Paper() { return TempPath("paper.igs.mha"); }
  static std::string* calibrateOutput_;
};

std::string* TipEstimatorCli::calibrateOutput_ = nullptr;

TEST_F(TipEstimatorCli, CalibrationSetsTheTipDistrustOnTheCleanSweep) {
  std::printf("%s", calibrateOutput_->c_str());
  // The raw tip against the model through the optical shaft: the tip sensor's EM noise (1.4 mm,
  // 0.5°) and the optical chain's, more than the shaft sensor's alone and less than twice both.
  EXPECT_GT(JsonNumber(*calibrateOutput_, "TipNoise_mm"), 1.0);
  EXPECT_LT(JsonNumber(*calibrateOutput_, "TipNoise_mm"), 4.0);
  EXPECT_GT(JsonNumber(*calibrateOutput_, "TipDistrustThreshold_mm"), 0.5);
  EXPECT_LT(JsonNumber(*calibrateOutput_, "TipDistrustThreshold_mm"), 6.0);
  const EMTrustCalibration found = ReadCalibration(PlusConfiguration::Load(Calibration().string()));
  ASSERT_TRUE(found.bending);
  ASSERT_TRUE(found.bending->tipDistrustThreshold_mm);
  EXPECT_EQ(found.bending->distrustSource, DistrustSource::kTip);
}

TEST_F(TipEstimatorCli, DetectWritesTheNewColumnsAndTheFusedTipBeatsTheRawOne) {
  const fs::path csv = TempPath("detect.csv");
  const std::string out = RunOk("detect " + Paper().string() + " --calibration " +
                                Calibration().string() + " --output " + csv.string() + " --json");
  std::printf("%s", out.c_str());
  EXPECT_LT(JsonNumber(out, "TipFusedErrorRms_mm"), JsonNumber(out, "TipErrorRms_mm"));
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  for (const char* column : {"TipDistrust_mm", "TipModelToTracker_m00", "TipFusedToTracker_m23"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  fs::remove(csv);
}

TEST_F(TipEstimatorCli, EvaluateComparesEveryEstimatorAndDistrust) {
  const fs::path folder = TempPath("evaluation");
  const std::string out =
      RunOk("evaluate " + Paper().string() + " --calibration " + Calibration().string() +
            " --output " + folder.string() + " --no-video --json");
  const nlohmann::json summary = nlohmann::json::parse(out.substr(out.find('{')));
  std::printf("%s\n", summary["Estimators"].dump(1).c_str());
  const nlohmann::json& errors = summary["Estimators"]["ErrorRms_mm"];
  ASSERT_TRUE(errors.contains("overall"));
  for (const auto& [distortion, e] : errors.items()) {
    if (distortion == "none") {
      // Undistorted: the fused tip is on the model through the optical shaft, no worse than raw.
      EXPECT_LE(e["TipFusedToTracker"].get<double>(), 1.05 * e["TipToTracker"].get<double>());
    } else if (distortion != "overall") {
      EXPECT_LT(e["TipFusedToTracker"].get<double>(), e["TipToTracker"].get<double>())
          << distortion;
    }
  }
  const nlohmann::json& jitter = summary["Estimators"]["JitterHeld_mm"];
  EXPECT_GT(jitter["Pairs"].get<double>(), 100.0);
  EXPECT_LT(jitter["TipFusedToTracker"].get<double>(), 1.0);
  EXPECT_LT(jitter["TipFusedToTracker"].get<double>(), jitter["TipToTracker"].get<double>());
  // The tip's own distrust detects tip errors of 5 mm better than the paper's δ.
  auto auc = [&](const char* key) {
    return summary["ROCByDistrust"][key]["5"]["AUC"].get<double>();
  };
  std::printf("AUC at 5 mm: delta %.3f, tip %.3f\n", auc("Distrust"), auc("TipDistrust_mm"));
  EXPECT_GT(auc("TipDistrust_mm"), auc("Distrust"));
  EXPECT_TRUE(fs::exists(folder / "estimators.csv"));
  std::ifstream page(folder / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Beyond the paper"), std::string::npos);
  EXPECT_NE(html.find("TipDistrust_mm"), std::string::npos) << "in the distrusts compared";
  fs::remove_all(folder);
}

// With the laparoscope video, Table 3 places the tip body's marker by the model-based and the
// fused tip too, and the fused tip takes the vision-corrected one where a frame gives it.
TEST_F(TipEstimatorCli, EvaluateWithTheVideoHasTheModelAndFusedRowsInTableThree) {
  const fs::path recording = TempPath("video.igs.mha"), folder = TempPath("video-evaluation");
  RunOk(
      "simulate --scenario paper-protocol --duration 40 --seed 4 --video-size 360x288 "
      "--output " +
      recording.string());
  const std::string out =
      RunOk("evaluate " + recording.string() + " --calibration " + Calibration().string() +
            " --output " + folder.string() + " --json");
  const nlohmann::json summary = nlohmann::json::parse(out.substr(out.find('{')));
  const nlohmann::json& distorted = summary["Overlay"]["Distorted"];
  std::printf("%s\n", distorted.dump(1).c_str());
  ASSERT_GT(distorted["Fused"]["Samples"].get<double>(), 50.0);
  // The fused tip where some estimate fits the model, the model-based one wherever it ran.
  EXPECT_LE(distorted["Fused"]["Samples"], distorted["ModelBased"]["Samples"]);
  EXPECT_LT(distorted["Fused"]["RMS"].get<double>(),
            distorted["ProjectedEMT"]["RMS"].get<double>());
  for (const char* suffix : {"", "_Laparoscope", "_Ultrasound"}) {
    fs::remove(TempPath(std::string("video") + suffix + ".igs.mha"));
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace emtrust
