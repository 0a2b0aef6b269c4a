#include "Views/qSlicerEMTrustVideoView.h"

#include <QVTKOpenGLStereoWidget.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>

#include <QTimer>
#include <QVBoxLayout>
#include <cstring>
#include <memory>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"

using emtrust::NodeImage;
using emtrust::SceneModel;
using emtrust::SceneNode;

class qSlicerEMTrustVideoViewPrivate {
 public:
  explicit qSlicerEMTrustVideoViewPrivate(qSlicerEMTrustVideoView& view);
  ~qSlicerEMTrustVideoViewPrivate();

  void SetModel(SceneModel* newModel);
  void ShowLatest();
  void CopyIntoPicture(const NodeImage& image);
  void FitCamera();

  QVTKOpenGLStereoWidget* vtkWidget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> picture;
  vtkNew<vtkTexture> texture;
  vtkNew<vtkPlaneSource> quad;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkTextActor> noVideo;
  vtkNew<vtkCallbackCommand> fitBeforeRender;
  QTimer renderTimer;
  SceneModel* model = nullptr;
  int observer = 0;
  std::shared_ptr<const NodeImage> latest;  // held until the next frame replaces it
  bool fresh = false;                       // latest is not in the picture yet
  quint64 shown = 0;
  std::uint64_t renders = 0;
};

qSlicerEMTrustVideoViewPrivate::qSlicerEMTrustVideoViewPrivate(qSlicerEMTrustVideoView& view)
    : vtkWidget(new QVTKOpenGLStereoWidget(&view)) {
  auto* layout = new QVBoxLayout(&view);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtkWidget);
  // No multisampling: a picture has no edges to smooth, and with Mesa's software renderer it
  // made an empty render 18 times dearer (ViewsBenchmark).
  window->SetMultiSamples(0);
  vtkWidget->setRenderWindow(window);
  window->AddRenderer(renderer);
  // A video is looked at, not turned: no interaction.
  window->GetInteractor()->SetInteractorStyle(nullptr);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  // The picture as the texture of a rectangle, pixel (i, j) centred at (i, j): the texture takes
  // the picture's bytes as they are, where vtkImageActor's mapper copied them again each frame
  // (a frame cost about a quarter more with it, ViewsBenchmark).
  texture->SetInputData(picture);
  mapper->SetInputConnection(quad->GetOutputPort());
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->LightingOff();
  actor->VisibilityOff();
  renderer->AddActor(actor);
  noVideo->SetInput("no video");
  vtkTextProperty* text = noVideo->GetTextProperty();
  text->SetFontSize(24);
  text->SetColor(0.6, 0.6, 0.6);
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToCentered();
  noVideo->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  noVideo->GetPositionCoordinate()->SetValue(0.5, 0.5);
  renderer->AddViewProp(noVideo);
  // Every render fits the camera to the viewport as it is then, resizes included.
  fitBeforeRender->SetClientData(this);
  fitBeforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<qSlicerEMTrustVideoViewPrivate*>(self)->FitCamera();
  });
  renderer->AddObserver(vtkCommand::StartEvent, fitBeforeRender);
  // Changes of one dispatch are collected and drawn once, when control is back in the loop.
  renderTimer.setSingleShot(true);
  renderTimer.setInterval(0);
  QObject::connect(&renderTimer, &QTimer::timeout, &view, [this] { ShowLatest(); });
}

qSlicerEMTrustVideoViewPrivate::~qSlicerEMTrustVideoViewPrivate() { SetModel(nullptr); }

void qSlicerEMTrustVideoViewPrivate::SetModel(SceneModel* newModel) {
  if (model) model->Unobserve(observer);
  model = newModel;
  latest.reset();
  fresh = false;
  shown = 0;
  if (!model) return;
  observer = model->Observe(emtrust::outputs::kOverlay, [this](const SceneNode& node) {
    if (!node.image) return;
    latest = node.image;
    fresh = true;
    renderTimer.start();
  });
}

void qSlicerEMTrustVideoViewPrivate::ShowLatest() {
  if (fresh) {
    CopyIntoPicture(*latest);
    fresh = false;
    ++shown;
  }
  actor->SetVisibility(shown > 0);
  noVideo->SetVisibility(shown == 0);
  window->Render();
  ++renders;
}

// Texture rows run bottom-up, the frame's top-down: the rows go in reversed. Same size and
// format: the picture's buffer and its rectangle are kept.
void qSlicerEMTrustVideoViewPrivate::CopyIntoPicture(const NodeImage& image) {
  const int components = emtrust::ComponentCount(image.format);
  int* dimensions = picture->GetDimensions();
  if (dimensions[0] != image.width || dimensions[1] != image.height ||
      picture->GetNumberOfScalarComponents() != components) {
    picture->SetDimensions(image.width, image.height, 1);
    picture->AllocateScalars(VTK_UNSIGNED_CHAR, components);
    quad->SetOrigin(-0.5, -0.5, 0.0);
    quad->SetPoint1(image.width - 0.5, -0.5, 0.0);
    quad->SetPoint2(-0.5, image.height - 0.5, 0.0);
  }
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * components;
  auto* rows = static_cast<std::uint8_t*>(picture->GetScalarPointer());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(rows + (image.height - 1 - y) * rowBytes, image.pixels.data() + y * rowBytes,
                rowBytes);
  }
  picture->Modified();
}

// The whole picture in the viewport, as large as fits: the parallel scale is half the visible
// height in picture pixels, which the picture's height or width fills, whichever is tighter.
void qSlicerEMTrustVideoViewPrivate::FitCamera() {
  int* dimensions = picture->GetDimensions();
  const int* viewport = renderer->GetSize();
  if (dimensions[0] < 1 || dimensions[1] < 1 || viewport[0] < 1 || viewport[1] < 1) return;
  const double width = dimensions[0];
  const double height = dimensions[1];
  const double viewportAspect = double(viewport[0]) / viewport[1];
  const double visibleHeight = std::max(height, width / viewportAspect);
  // Blending texels only where the picture is magnified: shown at its size or smaller, the
  // nearest texel is as good, and with Mesa's software renderer blending made a frame cost half
  // as much again (ViewsBenchmark).
  texture->SetInterpolate(viewport[1] > visibleHeight * 1.001);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelScale(0.5 * visibleHeight);
  // Pixel centres sit at 0 … n − 1, so the picture's middle is at (n − 1) / 2.
  const double x = 0.5 * (width - 1.0);
  const double y = 0.5 * (height - 1.0);
  camera->SetFocalPoint(x, y, 0.0);
  camera->SetPosition(x, y, 1000.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
}

qSlicerEMTrustVideoView::qSlicerEMTrustVideoView(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustVideoViewPrivate(*this)) {}

qSlicerEMTrustVideoView::~qSlicerEMTrustVideoView() = default;

std::uint64_t qSlicerEMTrustVideoView::renders() const { return d_func()->renders; }

void qSlicerEMTrustVideoView::setSceneModel(emtrust::SceneModel* model) {
  Q_D(qSlicerEMTrustVideoView);
  d->SetModel(model);
  d->renderTimer.start();
}

quint64 qSlicerEMTrustVideoView::framesShown() const {
  Q_D(const qSlicerEMTrustVideoView);
  return d->shown;
}
