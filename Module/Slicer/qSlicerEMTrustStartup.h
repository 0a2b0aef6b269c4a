#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

class qSlicerAbstractCoreModule;
class qSlicerEMTrustModuleWidget;

// Start-up work for a Slicer without Python (scripts/slicer-demo.sh, the SlicerApp tests), asked
// for by environment variables that the module reads once, when Slicer has started:
//   EMTRUST_SLICER_START=1            open EMTrust's panel and press Start, once the scene given on
//                                     the command line is loaded (its parameter node: input,
//                                     calibration)
//   EMTRUST_SLICER_CREATE_MODELS=1    and press Create models
//   EMTRUST_SLICER_SNAPSHOT=F.png     once S seconds have passed (and, while running, a state
//                                     other than UNKNOWN has held for a second), write the main
//                                     window to F.png and the scene's report to F.png.json
//                                     (qSlicerEMTrustSceneReport), then quit: status 0, or 1 when
//                                     no state held within S + 60 s or Start was refused
//   EMTRUST_SLICER_SNAPSHOT_AFTER_S=S (default 0)
// With either, the main window takes the whole screen. Without them it does nothing.
class qSlicerEMTrustStartup : public QObject {
  Q_OBJECT

 public:
  static void InstallFromEnvironment(qSlicerAbstractCoreModule* module);

 private slots:
  void onStartupCompleted();
  void poll();

 private:
  explicit qSlicerEMTrustStartup(qSlicerAbstractCoreModule* module);
  qSlicerEMTrustModuleWidget* openPanel();
  bool startWhenParametersAreThere();
  void snapshotAndQuit(int status);
  void framePictureOnce();

  qSlicerAbstractCoreModule* module_;
  bool start_ = false;
  bool createModels_ = false;
  QString snapshot_;
  double after_s_ = 0.0;
  QTimer poll_;
  QElapsedTimer sinceStart_;
  QElapsedTimer sinceKnownState_;
  bool knownState_ = false;
  bool framed_ = false;
  bool started_ = false;
};
