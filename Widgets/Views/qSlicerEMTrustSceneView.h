#pragma once

#include <QScopedPointer>
#include <QWidget>
#include <cstdint>

namespace emtrust {
class CameraModel;
class SceneModel;
struct TransducerShape;
}  // namespace emtrust
class qSlicerEMTrustSceneViewPrivate;

// The 3D scene in the tracker frame, built from the scene model's nodes: the transducer (rigid
// shaft to the shaft sensor, flexible section bent to the tip's pose), the live B-scan on its
// plane framed in the state's colour, the measured and corrected tips side by side with a
// legend (and the simulator's truth), the laparoscope with its view pyramid, the field
// generator. Trackball mouse interaction; "Reset view" frames everything present, and so does
// the view by itself as items first appear until the user moves the camera. Rendered at most
// once per SceneModel::DispatchChanges() (the host's display-rate timer), from the model's
// observers; once its props exist nothing is created per frame. VTK stays inside.
class qSlicerEMTrustSceneView : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustSceneView(QWidget* parent = nullptr);
  ~qSlicerEMTrustSceneView() override;

  // Renders so far (at most one per dispatch that changed what it shows), for the benchmark.
  std::uint64_t renders() const;

  // The model to show (nullptr: none). It must outlive the view, or be replaced first: the view
  // observes it and stops observing when replaced or destroyed.
  void setSceneModel(emtrust::SceneModel* model);
  // The laparoscope's intrinsics for its view pyramid (copied); nullptr: a nominal 70° one.
  void setCameraModel(const emtrust::CameraModel* camera);
  // The transducer's size and axes (the simulator's by default).
  void setTransducerShape(const emtrust::TransducerShape& shape);

 public slots:
  // Turns to the overview direction (OverviewDirection, Logic/Scene/SceneShapes.h: the B-scan
  // face on, from the laparoscope's side) and frames everything present.
  void resetView();

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustSceneView)
  Q_DISABLE_COPY(qSlicerEMTrustSceneView)
  QScopedPointer<qSlicerEMTrustSceneViewPrivate> d_ptr;
};
