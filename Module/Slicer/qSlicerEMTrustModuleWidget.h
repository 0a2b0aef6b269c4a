#pragma once

#include "qSlicerAbstractModuleWidget.h"
#include "qSlicerEMTrustModuleExport.h"

class qSlicerEMTrustModuleWidgetPrivate;

// EMTrust's panel in Slicer: input selection, the calibration file, start / stop, the shared
// widgets (Widgets/: state indicator, distrust plot, settings, calibration capture) and the
// "Create models" button. It only shows and sets: the work is the logic's core
// (MrmlModuleCore), whose Update() a display-rate timer calls on Slicer's main thread. What it
// shows comes from the scene's parameter node, also after a scene is loaded.
class Q_SLICER_QTMODULES_EMTRUST_EXPORT qSlicerEMTrustModuleWidget
    : public qSlicerAbstractModuleWidget {
  Q_OBJECT

 public:
  typedef qSlicerAbstractModuleWidget Superclass;
  explicit qSlicerEMTrustModuleWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustModuleWidget() override;

  void enter() override;

  // Start with what the panel shows (written to the parameter node first). Returns false, with
  // the reason in `error`, when the core refuses.
  bool start(QString* error);
  void stop();
  bool isRunning() const;

 public slots:
  void createModels();
  // The panel from the scene's parameter node (input, upstream, calibration path).
  void updateFromParameterNode();

 protected slots:
  void loadCalibration();
  void startOrStop();
  void update();
  // The logic is about to stop its session (the scene closes): the widgets let go of it.
  void detachSession();

 protected:
  void setup() override;
  QScopedPointer<qSlicerEMTrustModuleWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustModuleWidget)
  Q_DISABLE_COPY(qSlicerEMTrustModuleWidget)
};
