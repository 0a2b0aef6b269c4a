#pragma once

#include <QScopedPointer>
#include <QWidget>

namespace emtrust {
class SceneModel;
}
class qSlicerEMTrustStateWidgetPrivate;

// The trust state as a surgeon's assistant reads it at a glance: a large panel filled in the
// colour the overlay outlines the B-scan with (OutlineStyleOf), the state's name, what it means
// in a sentence and the pipeline's reason when it gives one, the distrust with its translational
// and rotational parts, and the threshold; with a bending calibration also the tip's own
// distrust with its threshold and the fused tip's σ with its limit, first where the tip's
// distrust sets the state. It follows the scene model's EMTrustStatus node and distrust
// scalars; UNKNOWN shows no distrust numbers, as the last ones are no longer current.
class qSlicerEMTrustStateWidget : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustStateWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustStateWidget() override;

  // Shows the model's current values and follows its changes (on DispatchChanges); null shows
  // UNKNOWN. The model must outlive the widget or be replaced first.
  void setSceneModel(emtrust::SceneModel* model);
  emtrust::SceneModel* sceneModel() const;

  double threshold() const;  // NaN until set

 public slots:
  // The distrust threshold in use: the host sets it, as the settings panel may change it.
  void setThreshold(double threshold);
  // With a bending calibration (a NaN threshold without one): the threshold on the tip's
  // distrust, whether it sets the state, and the fused tip's σ limit.
  void setTipThresholds(double threshold_mm, bool setsState, double maxFusedSigma_mm);

 protected:
  QScopedPointer<qSlicerEMTrustStateWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustStateWidget)
  Q_DISABLE_COPY(qSlicerEMTrustStateWidget)
};
