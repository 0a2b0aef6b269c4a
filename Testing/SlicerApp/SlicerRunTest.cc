// The real Slicer application (SlicerApp-real) as a user starts it, under Xvfb:
//  - the README's `scripts/slicer-demo.sh --screenshot F.png --quit-after S`: EMTrust on
//    OpenIGTLinkIF's nodes from `emtrust devices`, Slicer quitting while it runs (exit status 0,
//    nothing in its log about leaks, crashes or refusals), the screenshot checked by its pixels
//    and the scene read back from F.png.json;
//  - EMTrust's extension archive (the `package` target) installed with SlicerOpenIGTLink's as
//    the Extensions Manager installs them (into a Slicer home of the test's own): Slicer loads
//    EMTrust from its extensions folder without --additional-module-paths.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <set>

#include "ChildProcess.h"
#include "Vision/BScanOverlay.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using testing::ChildProcess;

fs::path Folder() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::temp_directory_path() /
                          ("emtrust_slicer_run_" + std::to_string(getpid()) + "_" + test->name());
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// A script of the project's, run as a user runs it; its exit status (−1 after `bound`).
int RunScript(const std::vector<std::string>& words, const fs::path& log, milliseconds bound) {
  // The scripts build into and run from this test's own build folder (not ./build), with
  // Mesa's software GL as the tests inside Slicer have it.
  setenv("EMTRUST_BUILD_DIR", EMTRUST_BINARY_DIR, 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  std::vector<std::string> arguments = {std::string(EMTRUST_SOURCE_DIR) + "/scripts/" + words[0]};
  arguments.insert(arguments.end(), words.begin() + 1, words.end());
  ChildProcess script("/bin/bash", arguments, log, bound);
  return script.Wait();
}

// Slicer's own profile for the test: its settings, extensions and caches under `folder`.
void UseProfile(const fs::path& folder) {
  for (const char* sub : {"config", "cache", "data"}) fs::create_directories(folder / sub);
  setenv("HOME", folder.c_str(), 1);
  setenv("XDG_CONFIG_HOME", (folder / "config").c_str(), 1);
  setenv("XDG_CACHE_HOME", (folder / "cache").c_str(), 1);
  setenv("XDG_DATA_HOME", (folder / "data").c_str(), 1);
}

// Lines of Slicer's log that speak of leaks, crashes or refusals.
std::vector<std::string> Complaints(const std::string& log) {
  const std::regex bad(
      R"(leak|Leak|Segmentation|Aborted|core dumped|Start refused|snapshot not written)");
  std::vector<std::string> found;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (std::regex_search(line, bad)) found.push_back(line);
  }
  return found;
}

int CountNear(const cv::Mat& image, const OutlineStyle& colour, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      count += std::abs(bgr[2] - colour.red) <= tolerance &&
               std::abs(bgr[1] - colour.green) <= tolerance &&
               std::abs(bgr[0] - colour.blue) <= tolerance;
    }
  }
  return count;
}

TrustState StateNamed(const std::string& name) {
  for (TrustState s : {TrustState::kOk, TrustState::kDistorted, TrustState::kCorrected}) {
    if (name == ToString(s)) return s;
  }
  return TrustState::kUnknown;
}

TEST(SlicerRun, TheDemoShowsEMTrustOnOpenIgtLinkIfsNodesAndQuitsWhileRunning) {
  const fs::path folder = Folder();
  setenv("EMTRUST_DEMO_DIR", (folder / "demo").c_str(), 1);
  const fs::path picture = folder / "slicer.png";
  const int status =
      RunScript({"slicer-demo.sh", "--screenshot", picture.string(), "--quit-after", "12"},
                folder / "demo.log", milliseconds(900000));
  const std::string slicerLog = Read(folder / "demo" / "slicer.log");
  ASSERT_EQ(status, 0) << Read(folder / "demo.log") << slicerLog;
  EXPECT_TRUE(Complaints(slicerLog).empty()) << Complaints(slicerLog).front();

  const nlohmann::json report = ReadJson(picture.string() + ".json");
  ASSERT_TRUE(report.is_object()) << "no scene report";
  EXPECT_EQ(report["Application"], "Slicer");
  EXPECT_EQ(report["Version"].get<std::string>().rfind("5.2.", 0), 0u) << report["Version"];
  const auto modules = report["Modules"].get<std::set<std::string>>();
  EXPECT_TRUE(modules.count("EMTrust") && modules.count("OpenIGTLinkIF"));
  EXPECT_EQ(report["Input"], "OpenIGTLinkIF");
  EXPECT_GT(report["InputMessagesForwarded"].get<int>(), 100);
  EXPECT_EQ(report["InputMessagesStampedBySender"], report["InputMessagesForwarded"]);
  const nlohmann::json& nodes = report["Nodes"];
  for (const char* name : {"TipToTracker", "ShaftToTracker"}) {
    ASSERT_TRUE(nodes.contains(name)) << name;
    EXPECT_EQ(nodes[name]["Class"], "vtkMRMLLinearTransformNode");
    const std::string state = nodes[name]["Attributes"].value("EMTrust.State", "");
    EXPECT_TRUE(state == "OK" || state == "DISTORTED" || state == "CORRECTED")
        << name << ": " << state;
  }
  ASSERT_TRUE(nodes.contains("Ultrasound"));
  EXPECT_EQ(nodes["Ultrasound"]["Class"], "vtkMRMLScalarVolumeNode");
  EXPECT_EQ(nodes["Ultrasound"]["Parent"], "ImageToTracker");
  for (const char* name : {"ShaftBodyToTracker", "EmBodyToTracker", "TipToEmTracker"}) {
    ASSERT_TRUE(nodes.contains(name)) << name << " (OpenIGTLinkIF's)";
    EXPECT_EQ(nodes[name]["Class"], "vtkMRMLLinearTransformNode");
  }
  EXPECT_EQ(nodes["EMTrustDevices"]["Class"], "vtkMRMLIGTLConnectorNode");
  for (const auto& [model, parent] :
       {std::pair{"EMTrustShaft", "ShaftToTracker"}, std::pair{"EMTrustTip", "TipToTracker"},
        std::pair{"EMTrustBScan", "ImageToTracker"},
        std::pair{"EMTrustBScanFrame", "ImageToTracker"}}) {
    ASSERT_TRUE(nodes.contains(model)) << model;
    EXPECT_EQ(nodes[model]["Parent"], parent) << model;
  }

  const cv::Mat image = cv::imread(picture.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_GE(image.cols, 1024);
  EXPECT_GE(image.rows, 700);
  EXPECT_EQ(report["Screenshot"]["Width"], image.cols);
  // The B-scan's frame in the 3D view, in the colour of the state the scene holds.
  const OutlineStyle colour = OutlineStyleOf(StateNamed(report["State"]));
  EXPECT_GT(CountNear(image, colour, 30), 100)
      << "no " << report["State"] << " frame in the picture";
}

TEST(SlicerRun, ItsExtensionArchiveInstalledAsTheExtensionsManagerDoesIsLoaded) {
  const fs::path folder = Folder();
  ChildProcess package("/usr/bin/cmake", {"--build", EMTRUST_BINARY_DIR, "--target", "package"},
                       folder / "package.log", milliseconds(600000));
  ASSERT_EQ(package.Wait(), 0) << Read(folder / "package.log");
  // The newest of each: the build folder keeps the archives of earlier commits (named by them).
  const auto newest = [](const fs::path& dir, const std::regex& named) {
    fs::path found;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!std::regex_match(entry.path().filename().string(), named)) continue;
      if (found.empty() || fs::last_write_time(entry) > fs::last_write_time(found)) {
        found = entry.path();
      }
    }
    return found;
  };
  std::vector<fs::path> archives;
  for (const auto& [dir, pattern] :
       {std::pair{EMTRUST_BINARY_DIR, R"(.*-EMTrust-.*\.tar\.gz)"},
        std::pair{SLICER_OPENIGTLINK_PACKAGE_DIR, R"(.*-SlicerOpenIGTLink-.*\.tar\.gz)"}}) {
    const fs::path archive = newest(dir, std::regex(pattern));
    if (!archive.empty()) archives.push_back(archive);
  }
  ASSERT_EQ(archives.size(), 2u) << "EMTrust's and SlicerOpenIGTLink's archives";

  UseProfile(folder / "profile");
  // This Slicer keeps its extensions in its home (Slicer's default: settings in the application
  // folder); one of the test's own, as scripts/slicer-env.sh makes it.
  const fs::path home = folder / "slicer-home";
  setenv("EMTRUST_SLICER_HOME", home.c_str(), 1);
  // As a user who has read Slicer's start-up disclaimer ("Don't show again": OK).
  fs::create_directories(folder / "profile" / "config" / "NA-MIC");
  std::ofstream(folder / "profile" / "config" / "NA-MIC" / "Slicer.ini")
      << "[MainWindow]\nDontShowDisclaimerMessage=1024\n";
  for (const fs::path& archive : archives) {
    ASSERT_EQ(RunScript({"slicer-install-extension.sh", archive.string()}, folder / "install.log",
                        milliseconds(120000)),
              0)
        << Read(folder / "install.log");
  }
  const fs::path extensions = home / "NA-MIC" / SLICER_EXTENSIONS_DIRNAME;
  const std::string description = Read(extensions / "EMTrust.s4ext");
  for (const char* field : {"homepage", "category", "contributors", "description", "iconurl",
                            "screenshoturls", "depends", "status", "scm"}) {
    const std::regex line("(^|\n)" + std::string(field) + " +[^ \n]+");
    EXPECT_TRUE(std::regex_search(description, line)) << "EMTrust.s4ext has no " << field << "\n"
                                                      << description;
  }
  EXPECT_NE(description.find("depends SlicerOpenIGTLink"), std::string::npos) << description;

  const fs::path picture = folder / "installed.png";
  setenv("EMTRUST_SLICER_SNAPSHOT", picture.c_str(), 1);
  const int status = RunScript({"slicer.sh", "--installed-extensions-only", "--no-splash"},
                               folder / "slicer.log", milliseconds(300000));
  unsetenv("EMTRUST_SLICER_SNAPSHOT");
  unsetenv("EMTRUST_SLICER_HOME");
  ASSERT_EQ(status, 0) << Read(folder / "slicer.log");
  const nlohmann::json report = ReadJson(picture.string() + ".json");
  ASSERT_TRUE(report.is_object()) << Read(folder / "slicer.log");
  const auto modules = report["Modules"].get<std::set<std::string>>();
  EXPECT_TRUE(modules.count("EMTrust")) << "EMTrust not loaded from " << extensions;
  EXPECT_TRUE(modules.count("OpenIGTLinkIF"));
  const std::string path = report["ModulePath"].get<std::string>();
  EXPECT_EQ(path.rfind(extensions.string(), 0), 0u) << "EMTrust loaded from " << path;
}

}  // namespace
}  // namespace emtrust
