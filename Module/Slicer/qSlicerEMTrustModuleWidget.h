#pragma once

#include "qSlicerAbstractModuleWidget.h"
#include "qSlicerEMTrustModuleExport.h"

class qSlicerEMTrustModuleWidgetPrivate;

// EMTrust's panel in Slicer: input selection, the calibration file, start / stop, the shared
// widgets (Widgets/: state indicator, distrust plot, settings, calibration capture) and the
// "Create models" button. It only shows and sets: the work is the logic's core
// (MrmlModuleCore), whose Update() a display-rate timer calls on Slicer's main thread.
class Q_SLICER_QTMODULES_EMTRUST_EXPORT qSlicerEMTrustModuleWidget
    : public qSlicerAbstractModuleWidget {
  Q_OBJECT

 public:
  typedef qSlicerAbstractModuleWidget Superclass;
  explicit qSlicerEMTrustModuleWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustModuleWidget() override;

 protected slots:
  void loadCalibration();
  void startOrStop();
  void createModels();
  void update();

 protected:
  void setup() override;
  QScopedPointer<qSlicerEMTrustModuleWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustModuleWidget);
  Q_DISABLE_COPY(qSlicerEMTrustModuleWidget);
};
