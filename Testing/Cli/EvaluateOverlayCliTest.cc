// `emtrust evaluate` on a simulated paper-protocol recording with its laparoscope video: the
// paper's Table 3 (overlay errors) written, within bounds that follow from the simulator's noise,
// and ordered as the distortion and the corrections must order it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CommandRun.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::RunEmtrust;

class EvaluateOverlayCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("emtrust_evaluate_overlay_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    int code = 0;
    const std::string out = RunEmtrust(
        "simulate --scenario paper-protocol --seed 3 --duration 30 --video-size 360x288 "
        "--output " +
            File("p.igs.mha") + " --truth-calibration " + File("t.xml"),
        &code);
    ASSERT_EQ(code, 0) << out;
    output_ = RunEmtrust("evaluate " + File("p.igs.mha") + " --calibration " + File("t.xml") +
                             " --output " + File("eval") + " --json",
                         &code);
    ASSERT_EQ(code, 0) << output_;
    summary_ = nlohmann::json::parse(output_.substr(output_.rfind("\n{") + 1));
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }
  static std::string File(const std::string& name) { return (folder_ / name).string(); }
  static double At(const char* group, const char* estimator, const char* figure) {
    return summary_["Overlay"][group][estimator][figure].get<double>();
  }
  static fs::path folder_;
  static std::string output_;
  static nlohmann::json summary_;
};
fs::path EvaluateOverlayCli::folder_;
std::string EvaluateOverlayCli::output_;
nlohmann::json EvaluateOverlayCli::summary_;

TEST_F(EvaluateOverlayCli, WritesTable3AndSegmentsTheMarker) {
  ASSERT_TRUE(summary_.contains("Overlay")) << output_;
  EXPECT_GT(fs::file_size(folder_ / "eval" / "overlay.csv"), 0u);
  EXPECT_NE(output_.find("layout of Feuerstein 2008, Table 3"), std::string::npos);
  const nlohmann::json& frames = summary_["OverlayFrames"];
  EXPECT_GT(frames["Segmented"].get<double>(), 50.0) << frames;
  for (const char* group : {"Undistorted", "Distorted"}) {
    for (const char* estimator :
         {"ProjectedOT", "ProjectedEMT", "RedundancyCorrection", "VisionCorrection"}) {
      EXPECT_GT(At(group, estimator, "Samples"), 10.0) << group << " " << estimator;
    }
  }
  std::ifstream page(folder_ / "eval" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Redundancy-based correction"), std::string::npos);
}

// The optical marker is off its image only by the tip body's optical noise (0.4 mm RMS) and the
// segmentation (under 0.5 px, 0.3 mm at 10 cm in a 360 px frame): RMS ≤ 1 mm. Raw EM in an
// undistorted field: the EM noise (1.4 mm RMS in 3-D, 1.1 mm of it in the image plane) and the
// optical noise of the camera and transmitter bodies: RMS ≤ 2 mm.
TEST_F(EvaluateOverlayCli, ErrorsFollowTheSimulatorsNoiseAndMetal) {
  EXPECT_LT(At("Undistorted", "ProjectedOT", "RMS"), 1.0);
  EXPECT_LT(At("Distorted", "ProjectedOT", "RMS"), 1.0);
  EXPECT_LT(At("Undistorted", "ProjectedEMT", "RMS"), 2.0);
  // The paper-scale metal: distorted raw EM far off (the paper's 10 mm mean), and the vision
  // correction, which sees the tip in this very image, better than raw EM there.
  EXPECT_GT(At("Distorted", "ProjectedEMT", "Mean"),
            3.0 * At("Undistorted", "ProjectedEMT", "Mean"));
  EXPECT_LT(At("Distorted", "VisionCorrection", "RMS"), At("Distorted", "ProjectedEMT", "RMS"));
  for (const char* group : {"Undistorted", "Distorted"}) {
    const double rms = At(group, "ProjectedEMT", "RMS");
    const double mean = At(group, "ProjectedEMT", "Mean");
    const double sd = At(group, "ProjectedEMT", "SD");
    EXPECT_NEAR(rms * rms, mean * mean + sd * sd, 1e-9 * rms * rms) << group;
    EXPECT_LE(At(group, "ProjectedEMT", "Min"), mean);
    EXPECT_GE(At(group, "ProjectedEMT", "Max"), mean);
  }
}

TEST_F(EvaluateOverlayCli, WithoutVideoTable3IsLeftOutAndSaysWhy) {
  int code = 0;
  const std::string out =
      RunEmtrust("evaluate " + File("p.igs.mha") + " --calibration " + File("t.xml") +
                     " --output " + File("novideo") + " --no-video --json",
                 &code);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out.substr(out.rfind("\n{") + 1));
  EXPECT_FALSE(summary.contains("Overlay"));
  EXPECT_FALSE(fs::exists(folder_ / "novideo" / "overlay.csv"));
  std::ifstream page(folder_ / "novideo" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("--no-video"), std::string::npos);
}

}  // namespace
}  // namespace emtrust
