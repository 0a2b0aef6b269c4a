#pragma once

#include <QScopedPointer>
#include <QWidget>
#include <memory>

namespace emtrust {
class HandEyeCapture;
class OnlineSession;
class PlusConfiguration;
}  // namespace emtrust

class qSlicerEMTrustCalibrationWidgetPrivate;

// The calibration panel: loads and saves the calibration file (a PLUS configuration), shows what
// it holds (SummarizeCalibration), and guides a hand-eye capture from the session's live streams
// (HandEyeCapture): stations so far, their axis spread, progress, the hint, then Solve (the
// solve of `emtrust calibrate handeye`) and Apply (the result written into the calibration,
// which the session then runs with). Works without a session too: load, show and save only.
// Errors are shown in the panel; no slot throws.
class qSlicerEMTrustCalibrationWidget : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustCalibrationWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustCalibrationWidget() override;

  // The session that Start captures from and Apply hands the calibration to; null for none. It
  // must outlive the panel or be unset first (a capture running on it stops).
  void setSession(emtrust::OnlineSession* session);
  // The capture the panel shows and solves; Start makes a new one for the session.
  void setCapture(std::shared_ptr<emtrust::HandEyeCapture> capture);
  std::shared_ptr<emtrust::HandEyeCapture> capture() const;

  // The calibration as loaded and applied to (empty until a file is loaded or set).
  const emtrust::PlusConfiguration& calibration() const;
  QString calibrationPath() const;
  // Shows `calibration` (a copy) as the panel's, without a file and without handing it to the
  // session: what the session was started with, so that Apply keeps the rest of it.
  void setCalibration(const emtrust::PlusConfiguration& calibration);

 public slots:
  // Each returns false, with the reason in the panel, when it did not succeed. A loaded file
  // also goes to the session; one the session refuses (no X, Y or threshold yet) is still
  // shown, to be completed by a capture, and the session keeps the calibration it has.
  bool loadCalibration(const QString& path);
  bool saveCalibration(const QString& path);
  bool startCapture();
  void stopCapture();
  void clearCapture();
  bool solve();
  bool apply();
  // Reads the capture's status into the panel (a timer calls it while a capture is shown).
  void updateCaptureStatus();

 private slots:
  void onLoadClicked();
  void onSaveClicked();

 private:
  QScopedPointer<qSlicerEMTrustCalibrationWidgetPrivate> d_ptr;
  Q_DECLARE_PRIVATE(qSlicerEMTrustCalibrationWidget)
  Q_DISABLE_COPY(qSlicerEMTrustCalibrationWidget)
};
