// `emtrust evaluate`'s report.html as a user opens it: the real binary on a simulated
// paper-protocol recording, the page rendered by headless Chromium (Debian's `chromium`) and its
// screenshot's pixels checked — the embedded ROC plot decoded, the tables drawn, text in their
// rows — and the page's HTML checked to fetch nothing from elsewhere.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "CommandRun.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::RunEmtrust;

// Pixels of `image` within `tolerance` of `colour` in every channel.
int PixelsNear(const cv::Mat& image, const cv::Vec3b& colour, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      count += std::abs(p[0] - colour[0]) <= tolerance && std::abs(p[1] - colour[1]) <= tolerance &&
               std::abs(p[2] - colour[2]) <= tolerance;
    }
  }
  return count;
}

// Rows of pixels holding at least `minimum` dark (text) pixels.
int RowsWithText(const cv::Mat& image, int minimum) {
  int rows = 0;
  for (int y = 0; y < image.rows; ++y) {
    int dark = 0;
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      dark += p[0] < 90 && p[1] < 90 && p[2] < 90;
    }
    rows += dark >= minimum;
  }
  return rows;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class EvaluatePage : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("emtrust_evaluate_page_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    int code = 0;
    std::string out = RunEmtrust(
        "simulate --scenario paper-protocol --seed 1 --duration 30 --no-images --output " +
            File("p.igs.mha") + " --truth-calibration " + File("t.xml"),
        &code);
    ASSERT_EQ(code, 0) << out;
    out = RunEmtrust("evaluate " + File("p.igs.mha") + " --calibration " + File("t.xml") +
                         " --output " + File("eval") + " --threshold 10",
                     &code);
    ASSERT_EQ(code, 0) << out;
    EXPECT_NE(out.find((folder_ / "eval" / "report.html").string()), std::string::npos)
        << "it says where its front page is: " << out;
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }
  fs::path folder_;
};

TEST_F(EvaluatePage, IsSelfContained) {
  const std::string html = ReadText(folder_ / "eval" / "report.html");
  ASSERT_GT(html.size(), 10000u);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
  // Every source a data: URI (std::regex would overflow its stack on a long one).
  int sources = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos;
       at = html.find("src=\"", at + 1), ++sources) {
    EXPECT_EQ(html.compare(at + 5, 22, "data:image/png;base64,"), 0) << html.substr(at, 80);
  }
  EXPECT_EQ(sources, 2) << "roc.png and roc-distrusts.png";
  EXPECT_NE(html.find("Table 1"), std::string::npos);
  EXPECT_NE(html.find("the best trade-off for 5 mm"), std::string::npos);
}

TEST_F(EvaluatePage, ChromiumRendersItsTablesAndItsPlot) {
  const std::string chromium = EMTRUST_CHROMIUM;
  if (chromium.empty() || chromium.find("NOTFOUND") != std::string::npos) {
    GTEST_SKIP() << "no chromium (scripts/install-deps.sh installs Debian's)";
  }
  const fs::path shot = folder_ / "page.png";
  // Root needs --no-sandbox; a profile of its own keeps it from the user's. `timeout` bounds a
  // browser that hangs: killed after 90 s, and with SIGKILL 10 s later.
  const std::string command = "timeout -k 10 90 " + chromium +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars "
                              "--no-first-run --user-data-dir=" +
                              File("profile") + " --screenshot=" + shot.string() +
                              " --window-size=1200,4000 file://" + File("eval/report.html") +
                              " > " + File("chromium.txt") + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "chromium: exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1)
      << " (124: timed out)\n"
      << ReadText(folder_ / "chromium.txt");
  const cv::Mat page = cv::imread(shot.string());
  ASSERT_EQ(page.cols, 1200) << ReadText(folder_ / "chromium.txt");
  ASSERT_EQ(page.rows, 4000);
  // Not blank: ink and table shading on well over a few percent of the page.
  const int white = PixelsNear(page, {255, 255, 255}, 3);
  EXPECT_LT(white, page.total() * 0.9);
  // The tables: their header shading (#eaeef2) and the paper's panels (#f5f6f7) drawn ...
  EXPECT_GT(PixelsNear(page, {242, 238, 234}, 1), 20000);
  EXPECT_GT(PixelsNear(page, {247, 246, 245}, 1), 50000);
  // ... with text in their rows: many pixel rows across the page hold dark glyphs.
  EXPECT_GT(RowsWithText(page, 30), 300);
  // The embedded ROC plot decoded: the curves of 2.5 mm (BGR 178 114 0) and 5 mm (0 94 213),
  // scaled by the browser, so near their colour.
  EXPECT_GT(PixelsNear(page, {178, 114, 0}, 40), 300);
  EXPECT_GT(PixelsNear(page, {0, 94, 213}, 40), 300);
}

}  // namespace
}  // namespace emtrust
