// Runs the `emtrust` binary as a user would, on recordings made by the test-support generator,
// and checks its files, its JSON and its errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PoseMatchers.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

struct ProcessResult {
  int exitCode = 0;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs a shell command line, capturing standard output and standard error.
ProcessResult Execute(const std::string& command, const fs::path& folder) {
  const fs::path errFile = folder / "stderr.txt";
  ProcessResult run;
  FILE* pipe = popen((command + " 2>" + errFile.string()).c_str(), "r");
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream errors(errFile);
  run.err.assign(std::istreambuf_iterator<char>(errors), std::istreambuf_iterator<char>());
  return run;
}

std::string Emtrust(const std::string& arguments) {
  return std::string(EMTRUST_EXECUTABLE) + " " + arguments;
}

std::string LastLine(const std::string& text) {
  std::string trimmed = text;
  while (!trimmed.empty() && trimmed.back() == '\n') trimmed.pop_back();
  return trimmed.substr(trimmed.rfind('\n') == std::string::npos ? 0 : trimmed.rfind('\n') + 1);
}

class CliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // CTest runs each test in its own process, two at a time: one folder per process.
    folder_ = new fs::path(fs::path(::testing::TempDir()) /
                           ("emtrust_cli_test_" + std::to_string(getpid())));
    fs::remove_all(*folder_);
    fs::create_directories(*folder_);
    const ProcessResult made =
        Execute(std::string(EMTRUST_SYNTHESIZE_EXECUTABLE) + " --seed 7 --duration 30 " +
                    "--output-dir " + folder_->string(),
                *folder_);
    ASSERT_EQ(made.exitCode, 0) << made.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*folder_);
    delete folder_;
  }
  static std::string File(const std::string& name) { return (*folder_ / name).string(); }
  static ProcessResult Calibrate(const std::string& output) {
    return Execute(
        Emtrust("calibrate handeye " + File("handeye.igs.mha") + " --output " + output + " --json"),
        *folder_);
  }
  static fs::path* folder_;
};

fs::path* CliTest::folder_ = nullptr;

TEST_F(CliTest, HandEyeWritesTheCalibrationAndJson) {
  const ProcessResult run = Calibrate(File("calib.xml"));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* key :
       {"\"ShaftToShaftBody\": [", "\"EmTrackerToEmBody\": [", "\"DistrustThreshold\": ",
        "\"ResidualRms_mm\": ", "\"ResidualRms_deg\": ", "\"Stations\": 20"}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key << " in " << run.out;
  }
  EXPECT_EQ(run.out.front(), '{');
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << "one line of JSON";

  const EMTrustCalibration found = ReadCalibration(PlusConfiguration::Load(File("calib.xml")));
  const EMTrustCalibration truth = ReadCalibration(PlusConfiguration::Load(File("truth.xml")));
  ASSERT_TRUE(found.shaftToShaftBody && found.emTrackerToEmBody && found.distrustThreshold);
  // 20 stations with the paper's noise: X within a few mm and a degree of the truth.
  EXPECT_TRUE(
      testing::PosesNear(*found.shaftToShaftBody, *truth.shaftToShaftBody, 3.0, RadFromDeg(1.0)));
  EXPECT_TRUE(
      testing::PosesNear(*found.emTrackerToEmBody, *truth.emTrackerToEmBody, 3.0, RadFromDeg(1.0)));
  EXPECT_GT(*found.distrustThreshold, 0.0);
}

TEST_F(CliTest, DetectWritesTheContractCsv) {
  ASSERT_EQ(Calibrate(File("calib_detect.xml")).exitCode, 0);
  const ProcessResult run =
      Execute(Emtrust("detect " + File("freehand.igs.mha") + " --calibration " +
                      File("calib_detect.xml") + " --output " + File("out.csv") + " --json"),
              *folder_);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream csv(File("out.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("Timestamp,Distrust,DistrustTranslation_mm,DistrustRotation_deg,State,"
                         "Reason,TipToTracker_m00,TipToTracker_m01,",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find(",TipToTracker_m33,TipRedundToTracker_m00,"), std::string::npos);
  // Then the vision-based correction's columns (DetectVisionCliTest fills them), and last the
  // bending model's, empty without one (TipEstimatorCliTest fills them).
  EXPECT_NE(header.find(",TipRedundToTracker_m33,TipVisionToTracker_m00,"), std::string::npos);
  EXPECT_NE(header.find(",TipVisionToTracker_m33,VisionReason,TipDistrust_mm,"), std::string::npos);
  const std::string last = "TipFusedToTracker_m32,TipFusedToTracker_m33,TipFusedSigma_mm";
  EXPECT_EQ(header.substr(header.size() - last.size()), last);
  int rows = 0, distorted = 0, unknown = 0;
  for (std::string line; std::getline(csv, line);) {
    ++rows;
    distorted += line.find(",DISTORTED,") != std::string::npos;
    unknown += line.find(",UNKNOWN,ShaftBodyToTracker is OUT_OF_VIEW,") != std::string::npos;
  }
  EXPECT_EQ(rows, 30 * 40);
  EXPECT_GT(distorted, 100);  // the plate and the rod segments
  EXPECT_EQ(unknown, 40);     // out of view for half a second every 15 s, at 40 Hz
  EXPECT_NE(run.out.find("\"TipRedundErrorRms_mm\""), std::string::npos) << run.out;
}

TEST_F(CliTest, DetectAnnotatesASequenceFile) {
  ASSERT_EQ(Calibrate(File("calib_seq.xml")).exitCode, 0);
  const ProcessResult run =
      Execute(Emtrust("detect " + File("freehand.igs.mha") + " --calibration " +
                      File("calib_seq.xml") + " --output " + File("out.igs.nrrd")),
              *folder_);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const Sequence annotated = ReadSequence(File("out.igs.nrrd"));
  ASSERT_EQ(annotated.frameCount(), 30u * 40u);
  const SequenceFrame& frame = annotated.frame(5);
  EXPECT_NE(FindTransform(frame, "TipRedundToTracker"), nullptr);
  EXPECT_NE(FindTransform(frame, "ShaftToTracker"), nullptr);
  ASSERT_NE(FindField(frame.fields, "State"), nullptr);
  EXPECT_EQ(*FindField(frame.fields, "State"), "OK");
  EXPECT_NE(FindField(frame.fields, "Distrust"), nullptr);
}

TEST_F(CliTest, BadInputGivesOneLineNamingTheFile) {
  const std::string corrupt = File("corrupt.igs.mha");
  {
    std::ifstream in(File("handeye.igs.mha"), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(corrupt, std::ios::binary) << text.substr(0, text.size() / 2);
  }
  ProcessResult run =
      Execute(Emtrust("calibrate handeye " + corrupt + " --output " + File("x.xml")), *folder_);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_EQ(LastLine(run.err).rfind("emtrust: " + corrupt + ":", 0), 0u) << run.err;
  EXPECT_FALSE(fs::exists(File("x.xml")));

  run = Execute(Emtrust("detect " + File("freehand.igs.mha") + " --calibration " +
                        File("truth.xml") + " --output " + File("y.csv")),
                *folder_);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(LastLine(run.err).find(File("truth.xml") + ": EMTrust DistrustThreshold"),
            std::string::npos)
      << run.err;

  run = Execute(Emtrust("detect /nonexistent.igs.mha --calibration " + File("truth.xml") +
                        " --output " + File("z.csv")),
                *folder_);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_EQ(run.err.rfind("emtrust: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("/nonexistent.igs.mha"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST_F(CliTest, ARecordingWithOtherNamesSaysWhichItHas) {
  const std::string plus = File("plusnames.igs.mha");
  Sequence other;
  SequenceFrame frame;
  frame.transforms.push_back({"ProbeToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  other.AddFrame(frame);
  WriteSequence(plus, other);
  ASSERT_EQ(Calibrate(File("calib_names.xml")).exitCode, 0);
  for (const std::string& verb : {"detect " + plus + " --calibration " + File("calib_names.xml") +
                                      " --output " + File("o.csv"),
                                  "calibrate handeye " + plus + " --output " + File("o.xml")}) {
    const ProcessResult run = Execute(Emtrust(verb), *folder_);
    EXPECT_NE(run.exitCode, 0);
    EXPECT_NE(LastLine(run.err).find(plus + ": transforms: expected frames with "),
              std::string::npos)
        << run.err;
    EXPECT_NE(LastLine(run.err).find("got only ProbeToTracker"), std::string::npos) << run.err;
  }
}

TEST_F(CliTest, TooFewStationsIsRefusedWithAReason) {
  const Sequence all = ReadSequence(File("handeye.igs.mha"));
  Sequence two(all.geometry());
  two.AddFrame(all.frame(0));
  two.AddFrame(all.frame(1));
  WriteSequence(File("two.igs.mha"), two);
  const ProcessResult run =
      Execute(Emtrust("calibrate handeye " + File("two.igs.mha") + " --output " + File("two.xml")),
              *folder_);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(LastLine(run.err).find("station"), std::string::npos) << run.err;
}

TEST_F(CliTest, HelpListsTheVerbs) {
  const ProcessResult run = Execute(Emtrust("--help"), *folder_);
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_NE(run.out.find("calibrate"), std::string::npos);
  EXPECT_NE(run.out.find("detect"), std::string::npos);
  EXPECT_EQ(Execute(Emtrust("detect --help"), *folder_).exitCode, 0);
  EXPECT_NE(Execute(Emtrust("frobnicate"), *folder_).exitCode, 0);
}

}  // namespace
}  // namespace emtrust
