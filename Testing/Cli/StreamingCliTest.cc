// Recordings of any length: `evaluate --jobs` pooling recordings evaluated at once into the
// tables of a serial run, byte for byte, with its progress on standard error; a video cut short
// keeping what `detect` and `evaluate` made of the frames before it and failing the command,
// naming the frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "CommandRun.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::RunEmtrust;

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class StreamingCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("emtrust_streaming_cli_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    for (int seed = 1; seed <= 3; ++seed) {
      int code = 0;
      const std::string out =
          RunEmtrust("simulate --scenario paper-protocol --seed " + std::to_string(seed) +
                         " --duration 8 --video-size 160x128 --no-bscans --output " +
                         File("p" + std::to_string(seed) + ".igs.mha") +
                         (seed == 1 ? " --truth-calibration " + File("t.xml") : std::string()),
                     &code);
      ASSERT_EQ(code, 0) << out;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }
  static std::string File(const std::string& name) { return (folder_ / name).string(); }
  static std::string Recordings() {
    return File("p1.igs.mha") + " " + File("p2.igs.mha") + " " + File("p3.igs.mha");
  }
  static fs::path folder_;
};
fs::path StreamingCli::folder_;

TEST_F(StreamingCli, EvaluateWithJobsGivesTheSerialRunsTablesByteForByte) {
  int code = 0;
  const std::string serial =
      RunEmtrust("evaluate " + Recordings() + " --calibration " + File("t.xml") + " --output " +
                     File("serial") + " --jobs 1",
                 &code);
  ASSERT_EQ(code, 0) << serial;
  const std::string parallel =
      RunEmtrust("evaluate " + Recordings() + " --calibration " + File("t.xml") + " --output " +
                     File("parallel") + " --jobs 3",
                 &code);
  ASSERT_EQ(code, 0) << parallel;
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(folder_ / "serial")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".csv" && name != "summary.json") continue;
    EXPECT_EQ(Bytes(entry.path()), Bytes(folder_ / "parallel" / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 5u) << "detection, roc, roc-curves, overlay .csv and summary.json";
  EXPECT_TRUE(fs::exists(folder_ / "serial" / "overlay.csv")) << serial;
  // What each recording says, in the order given, whatever order they finished in.
  auto lines = [](const std::string& out) {
    std::string kept;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
      if (line.find(" frames") != std::string::npos &&
          line.find(".igs.mha: ") != std::string::npos) {
        kept += line + "\n";
      }
    }
    return kept;
  };
  EXPECT_EQ(lines(serial), lines(parallel));
  // The progress, with the time left, ends done.
  EXPECT_NE(parallel.find("emtrust evaluate: 100 % (3 of 3 done)"), std::string::npos) << parallel;
  EXPECT_NE(parallel.find(" left"), std::string::npos);
}

TEST_F(StreamingCli, AVideoCutShortKeepsTheFramesBeforeAndFailsNamingTheFrame) {
  fs::copy_file(File("p1.igs.mha"), File("cut.igs.mha"));
  const std::string video = Bytes(File("p1_Laparoscope.igs.mha"));
  {
    std::ofstream out(File("cut_Laparoscope.igs.mha"), std::ios::binary);
    out.write(video.data(), std::streamsize(video.size() * 6 / 10));
  }
  int code = 0;
  const std::string detect = RunEmtrust("detect " + File("cut.igs.mha") + " --calibration " +
                                            File("t.xml") + " --output " + File("cut.csv"),
                                        &code);
  EXPECT_NE(code, 0) << detect;
  EXPECT_NE(detect.find("cut_Laparoscope.igs.mha: pixel data of frame "), std::string::npos)
      << detect;
  EXPECT_NE(detect.find("truncated"), std::string::npos) << detect;
  std::smatch stopped;
  ASSERT_TRUE(
      std::regex_search(detect, stopped, std::regex("correction stopped after ([0-9]+) frames")))
      << detect;
  EXPECT_GT(std::stoi(stopped[1]), 20) << "the frames before the cut were processed";
  EXPECT_GT(fs::file_size(File("cut.csv")), 1000u) << "and their rows written";

  const std::string evaluate = RunEmtrust("evaluate " + File("cut.igs.mha") + " --calibration " +
                                              File("t.xml") + " --output " + File("cut"),
                                          &code);
  EXPECT_NE(code, 0) << evaluate;
  EXPECT_NE(evaluate.find("pixel data of frame "), std::string::npos) << evaluate;
  EXPECT_TRUE(fs::exists(folder_ / "cut" / "overlay.csv")) << "Table 3 of the frames before";
  EXPECT_TRUE(fs::exists(folder_ / "cut" / "summary.json"));
}

}  // namespace
}  // namespace emtrust
