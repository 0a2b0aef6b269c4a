#include "Views/qSlicerEMTrustSceneView.h"

#include <QVTKOpenGLStereoWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <limits>
#include <memory>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"
#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Views/BScanPlaneProp.h"
#include "Views/FieldGeneratorProp.h"
#include "Views/LaparoscopeProp.h"
#include "Views/TipMarkerProps.h"
#include "Views/TransducerProp.h"

using emtrust::NodeImage;
using emtrust::SceneModel;
using emtrust::SceneNode;

class qSlicerEMTrustSceneViewPrivate {
 public:
  explicit qSlicerEMTrustSceneViewPrivate(qSlicerEMTrustSceneView& view);
  ~qSlicerEMTrustSceneViewPrivate();

  void SetModel(SceneModel* newModel);
  void OnNode(const SceneNode& node);
  void Draw();
  void UpdatePoses();
  void Reset();

  QVTKOpenGLStereoWidget* vtkWidget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> scene;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> onInteraction;
  emtrust::views::TransducerProp transducer{scene};
  emtrust::views::BScanPlaneProp bscan{scene};
  emtrust::views::LaparoscopeProp laparoscope{scene};
  emtrust::views::FieldGeneratorProp fieldGenerator{scene};
  emtrust::views::TipMarkerProps markers{scene};
  QTimer renderTimer;

  SceneModel* model = nullptr;
  int observer = 0;
  // What changed since the last draw, as the observers saw it.
  bool posesChanged = false;
  bool imageChanged = false;
  std::shared_ptr<const NodeImage> image;
  emtrust::TrustState state = emtrust::TrustState::kUnknown;
  std::array<double, emtrust::kTipMarkers> markerTimes_s;  // TipMarkerStyles' order
  std::optional<emtrust::Rigid3> cameraToTracker;
  // Reset by itself as items appear, until the user moves the camera.
  bool userMoved = false;
  int framedActors = 0;
  std::uint64_t renders = 0;
};

qSlicerEMTrustSceneViewPrivate::qSlicerEMTrustSceneViewPrivate(qSlicerEMTrustSceneView& view)
    : vtkWidget(new QVTKOpenGLStereoWidget(&view)) {
  markerTimes_s.fill(std::numeric_limits<double>::quiet_NaN());
  auto* reset = new QToolButton(&view);
  reset->setText(QObject::tr("Reset view"));
  reset->setToolTip(QObject::tr("Frame everything in the scene"));
  QObject::connect(reset, &QToolButton::clicked, &view, &qSlicerEMTrustSceneView::resetView);
  auto* bar = new QHBoxLayout;
  bar->addStretch();
  bar->addWidget(reset);
  auto* layout = new QVBoxLayout(&view);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(bar);
  layout->addWidget(vtkWidget, 1);

  // No multisampling: with Mesa's software renderer it made an empty render of 1000 × 760 cost
  // 97 ms instead of 5.5 (ViewsBenchmark); the lines stay sharp enough at their widths.
  window->SetMultiSamples(0);
  vtkWidget->setRenderWindow(window);
  window->AddRenderer(scene);
  const emtrust::SceneColour& top = emtrust::scene_colours::kBackgroundTop;
  const emtrust::SceneColour& bottom = emtrust::scene_colours::kBackgroundBottom;
  scene->GradientBackgroundOn();
  scene->SetBackground(bottom.red / 255.0, bottom.green / 255.0, bottom.blue / 255.0);
  scene->SetBackground2(top.red / 255.0, top.green / 255.0, top.blue / 255.0);
  window->GetInteractor()->SetInteractorStyle(style);
  onInteraction->SetClientData(this);
  onInteraction->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<qSlicerEMTrustSceneViewPrivate*>(self)->userMoved = true;
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  // Changes of one dispatch are collected and drawn once, when control is back in the loop.
  renderTimer.setSingleShot(true);
  renderTimer.setInterval(0);
  QObject::connect(&renderTimer, &QTimer::timeout, &view, [this] { Draw(); });
}

qSlicerEMTrustSceneViewPrivate::~qSlicerEMTrustSceneViewPrivate() { SetModel(nullptr); }

void qSlicerEMTrustSceneViewPrivate::SetModel(SceneModel* newModel) {
  if (model) model->Unobserve(observer);
  model = newModel;
  image.reset();
  posesChanged = true;
  imageChanged = false;
  if (!model) return;
  observer = model->Observe("", [this](const SceneNode& node) { OnNode(node); });
}

// Takes note of what a node's change means for the picture; the drawing waits for the timer.
void qSlicerEMTrustSceneViewPrivate::OnNode(const SceneNode& node) {
  if (node.name == emtrust::outputs::kUltrasound) {
    image = node.image;
    imageChanged = true;
  } else if (node.kind == emtrust::NodeKind::kStatus) {
    state = node.state;
  } else if (node.kind == emtrust::NodeKind::kTransform) {
    posesChanged = true;
    const auto& styles = emtrust::TipMarkerStyles();
    for (std::size_t i = 0; i < styles.size(); ++i) {
      if (node.name == styles[i].node) markerTimes_s[i] = node.time_s;
    }
  } else {
    return;  // scalars and the video frame: nothing of this view
  }
  renderTimer.start();
}

void qSlicerEMTrustSceneViewPrivate::Draw() {
  if (posesChanged) UpdatePoses();
  if (imageChanged && image) bscan.Show(*image);
  bscan.SetState(state);
  posesChanged = false;
  imageChanged = false;
  const int shown = scene->VisibleActorCount();
  if (!userMoved && shown > framedActors) Reset();
  framedActors = std::max(framedActors, shown);
  window->Render();
  ++renders;
}

void qSlicerEMTrustSceneViewPrivate::UpdatePoses() {
  using namespace emtrust;
  const auto pose = [this](const char* name) -> std::optional<Rigid3> {
    if (!model) return std::nullopt;
    return model->NodeToTracker(name);
  };
  const std::optional<Rigid3> tip = pose(outputs::kTipToTracker);
  transducer.Update(pose(outputs::kShaftToTracker), tip);
  cameraToTracker = pose(scene_nodes::kCameraToLapBody);
  laparoscope.Update(pose(scene_nodes::kLapBodyToTracker), cameraToTracker);
  fieldGenerator.Update(pose(scene_nodes::kEmTrackerToEmBody));
  const auto& styles = TipMarkerStyles();
  views::TipMarkerProps::Poses marked;
  for (std::size_t i = 0; i < styles.size(); ++i) {
    if (MarkerShown(markerTimes_s[i], markerTimes_s[0], styles[i].staleAfter_s)) {
      marked[i] = pose(styles[i].node);
    }
  }
  markers.Update(marked);
}

void qSlicerEMTrustSceneViewPrivate::Reset() {
  std::optional<emtrust::Rigid3> imageToTracker;
  if (image && image->placed) imageToTracker = image->imageToTracker;
  if (const auto view = emtrust::OverviewDirection(imageToTracker, cameraToTracker)) {
    vtkCamera* camera = scene->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition((-view->forward).eval().data());
    camera->SetViewUp(view->up.data());
  }
  scene->ResetCamera();
}

qSlicerEMTrustSceneView::qSlicerEMTrustSceneView(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustSceneViewPrivate(*this)) {}

qSlicerEMTrustSceneView::~qSlicerEMTrustSceneView() = default;

std::uint64_t qSlicerEMTrustSceneView::renders() const { return d_func()->renders; }

void qSlicerEMTrustSceneView::setSceneModel(emtrust::SceneModel* model) {
  Q_D(qSlicerEMTrustSceneView);
  d->SetModel(model);
  d->renderTimer.start();
}

void qSlicerEMTrustSceneView::setCameraModel(const emtrust::CameraModel* camera) {
  Q_D(qSlicerEMTrustSceneView);
  d->laparoscope.SetCamera(camera);
  d->renderTimer.start();
}

void qSlicerEMTrustSceneView::setTransducerShape(const emtrust::TransducerShape& shape) {
  Q_D(qSlicerEMTrustSceneView);
  d->transducer.SetShape(shape);
  d->posesChanged = true;
  d->renderTimer.start();
}

void qSlicerEMTrustSceneView::resetView() {
  Q_D(qSlicerEMTrustSceneView);
  d->userMoved = false;
  d->Reset();
  d->window->Render();
}
