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
// and rotational parts, and the threshold. It follows the scene model's EMTrustStatus node and
// distrust scalars; UNKNOWN shows no distrust numbers, as the last ones are no longer current.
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

 protected:
  QScopedPointer<qSlicerEMTrustStateWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustStateWidget)
  Q_DISABLE_COPY(qSlicerEMTrustStateWidget)
};
