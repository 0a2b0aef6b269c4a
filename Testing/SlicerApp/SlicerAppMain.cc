// The test program's main(): Slicer's application started as SlicerApp's own main() starts it
// (qSlicerApplicationHelper, qSlicerAppMainWindow, the module factories and search paths), with
// EMTrust's and SlicerOpenIGTLink's modules on its module path and a profile of its own, then the
// tests run in it; Slicer then quits, whatever still runs. Listing the tests needs no Slicer.
#include <gtest/gtest.h>
#include <qSlicerAppMainWindow.h>
#include <qSlicerApplication.h>
#include <qSlicerApplicationHelper.h>
#include <qSlicerStyle.h>
#include <stdlib.h>
#include <unistd.h>

#include <QSplashScreen>
#include <QTimer>
#include <filesystem>
#include <string>
#include <vector>

#include "SlicerApp.h"

namespace {

namespace fs = std::filesystem;

// Slicer's settings and caches in a folder of this run's own: HOME, XDG_*.
void UseOwnProfile() {
  const fs::path profile =
      fs::temp_directory_path() / ("emtrust_slicer_profile_" + std::to_string(getpid()));
  for (const char* sub : {"config", "cache", "data"}) fs::create_directories(profile / sub);
  setenv("HOME", profile.c_str(), 1);
  setenv("XDG_CONFIG_HOME", (profile / "config").c_str(), 1);
  setenv("XDG_CACHE_HOME", (profile / "cache").c_str(), 1);
  setenv("XDG_DATA_HOME", (profile / "data").c_str(), 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);  // Mesa's software GL under Xvfb
}

bool ListingOnly() { return ::testing::GTEST_FLAG(list_tests); }

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (ListingOnly()) return RUN_ALL_TESTS();
  UseOwnProfile();
  // --testing: Slicer's mode for module tests (no start-up disclaimer, settings of its own).
  std::vector<std::string> words = {argv[0],
                                    "--testing",
                                    "--no-splash",
                                    "--additional-module-paths",
                                    EMTRUST_SLICER_MODULES,
                                    SLICER_OPENIGTLINK_MODULES};
  std::vector<char*> arguments;
  for (std::string& word : words) arguments.push_back(word.data());
  int count = static_cast<int>(arguments.size());
  arguments.push_back(nullptr);

  qSlicerApplicationHelper::preInitializeApplication(argv[0], new qSlicerStyle);
  qSlicerApplication app(count, arguments.data());
  if (app.returnCode() != -1) return app.returnCode();
  // Emitted once the main window is first shown, within postInitializeApplication.
  bool startupCompleted = false;
  QObject::connect(&app, &qSlicerApplication::startupCompleted, [&] { startupCompleted = true; });
  QScopedPointer<qSlicerAppMainWindow> window;
  QScopedPointer<QSplashScreen> splash;
  const int started = qSlicerApplicationHelper::postInitializeApplication<qSlicerAppMainWindow>(
      app, splash, window);
  if (started != 0) return started;
  emtrust::testing::ProcessEventsUntil([&] { return startupCompleted; }, std::chrono::seconds(120));
  if (!startupCompleted) {
    fprintf(stderr, "Slicer did not complete its start-up\n");
    return 1;
  }
  const int result = RUN_ALL_TESTS();
  // As Slicer quits when told to (slicer.util.exit(), the snapshot hook): its event loop ends,
  // then the window and the application are torn down, whatever is still running.
  QTimer::singleShot(0, &app, [&] { app.exit(0); });
  app.exec();
  window.reset();
  return result;
}
