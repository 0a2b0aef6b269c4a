// EMTrustHost: the standalone application (README "EMTrustHost"). Everything it shows comes from
// the session's scene model; the work is done off the UI thread (Logic/Host/OnlineSession.h).
#include <QVTKOpenGLStereoWidget.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <cstdlib>

#include "HostArguments.h"
#include "HostWindow.h"
#include "qSlicerEMTrustResources.h"

namespace {

// A desktop to draw on: an X or Wayland display, or a Qt platform chosen on purpose.
bool HasDisplay() {
  for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
    const char* value = std::getenv(variable);
    if (value != nullptr && *value != '\0') return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  int exitCode = 0;
  const std::optional<emtrust::host::HostArguments> arguments =
      emtrust::host::ParseHostArguments(argc, argv, &exitCode);
  if (!arguments) return exitCode;
  if (!HasDisplay()) {
    std::fprintf(stderr,
                 "EMTrustHost: no display (DISPLAY is not set); the headless route is "
                 "`emtrust run`\n");
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication application(argc, argv);
  qSlicerEMTrustInitResources();
  try {
    HostWindow window(*arguments);
    window.show();
    // After --quit-after, the screenshot waits (at most 10 s) for a state that has held for
    // half a second, so that the video's outline and the indicator show the same state.
    QTimer settle;
    int waited_ms = 0;
    QObject::connect(&settle, &QTimer::timeout, &window, [&] {
      waited_ms += settle.interval();
      if (window.stateHeldFor_s() < 0.5 && waited_ms < 10000) return;
      settle.stop();
      const bool saved = arguments->screenshot.empty() ||
                         window.saveScreenshot(QString::fromStdString(arguments->screenshot));
      application.exit(saved ? 0 : 1);
    });
    if (arguments->quitAfter_s) {
      QTimer::singleShot(static_cast<int>(*arguments->quitAfter_s * 1000.0), &window,
                         [&] { settle.start(50); });
    }
    return application.exec();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "EMTrustHost: %s\n", error.what());
    return 2;
  }
}
