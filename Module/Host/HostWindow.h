#pragma once

#include <QMainWindow>
#include <QScopedPointer>

#include "HostArguments.h"

class HostWindowPrivate;

namespace emtrust {
class OnlineSession;
class SceneModel;
}  // namespace emtrust

// EMTrustHost's main window: the laparoscope video with the overlay and the 3D scene side by
// side, the trust state, the distrust plot, and the connection, settings and calibration panels
// docked; menus for the calibration file, the recording, the connection and the view. It owns the
// scene model and the session; its timer dispatches the model's changes to the widgets at the
// display's rate, which is all the UI thread does besides drawing.
class HostWindow : public QMainWindow {
  Q_OBJECT
 public:
  // Throws InputError for a calibration that cannot be used.
  explicit HostWindow(const emtrust::host::HostArguments& arguments);
  ~HostWindow() override;

  emtrust::SceneModel& model();
  emtrust::OnlineSession& session();
  // How often the window has dispatched changes to its widgets (redraw rounds), for the
  // benchmark.
  std::uint64_t dispatches() const;

 public slots:
  void openCalibration();
  void saveCalibration();
  void startRecording();
  void stopRecording();
  void resetView();
  // Saves the whole window as it shows on the screen; false (with why on standard error) when
  // it could not.
  bool saveScreenshot(const QString& path);

 private slots:
  void dispatch();

 private:
  QScopedPointer<HostWindowPrivate> d_ptr;
  Q_DECLARE_PRIVATE(HostWindow)
  Q_DISABLE_COPY(HostWindow)
};
