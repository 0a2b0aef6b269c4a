#pragma once

#include <QScopedPointer>
#include <QWidget>
#include <cstdint>

namespace emtrust {
class SceneModel;
}
class qSlicerEMTrustVideoViewPrivate;

// The laparoscope video with the B-scan overlay as the pipeline draws it: the scene model's
// `Overlay` image, shown whole in the widget with its aspect ratio kept (bars where the widget's
// shape differs), or "no video" until a frame has come. Rendered at most once per
// SceneModel::DispatchChanges() (the host's display-rate timer), from the model's observers;
// same-size frames reuse one image buffer. VTK stays inside (a QVTKOpenGLStereoWidget child).
class qSlicerEMTrustVideoView : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustVideoView(QWidget* parent = nullptr);
  ~qSlicerEMTrustVideoView() override;

  // Renders so far (at most one per dispatch that changed what it shows), for the benchmark.
  std::uint64_t renders() const;

  // The model whose Overlay is shown (nullptr: none). It must outlive the view, or be replaced
  // first: the view observes it and stops observing when replaced or destroyed.
  void setSceneModel(emtrust::SceneModel* model);

  // Frames of the current model shown so far.
  quint64 framesShown() const;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustVideoView)
  Q_DISABLE_COPY(qSlicerEMTrustVideoView)
  QScopedPointer<qSlicerEMTrustVideoViewPrivate> d_ptr;
};
