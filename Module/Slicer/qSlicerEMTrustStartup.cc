#include "qSlicerEMTrustStartup.h"

#include <qMRMLSliceView.h>
#include <qMRMLSliceWidget.h>
#include <qMRMLThreeDView.h>
#include <qMRMLThreeDWidget.h>
#include <qSlicerAbstractCoreModule.h>
#include <qSlicerApplication.h>
#include <qSlicerLayoutManager.h>
#include <vtkMRMLDisplayableNode.h>
#include <vtkMRMLLayoutNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkMRMLSliceLogic.h>
#include <vtkMRMLSliceNode.h>
#include <vtkRenderer.h>
#include <vtkSlicerApplicationLogic.h>

#include <QDebug>
#include <QMainWindow>
#include <QScreen>
#include <algorithm>

#include "qSlicerEMTrustModuleWidget.h"
#include "qSlicerEMTrustSceneReport.h"

namespace {

constexpr double kStateHeld_s = 1.0;
constexpr double kGiveUpAfter_s = 60.0;

bool Flag(const char* name) { return qEnvironmentVariableIntValue(name) != 0; }

const char* StateShown(vtkMRMLScene* scene) {
  vtkMRMLNode* tip = scene ? scene->GetFirstNodeByName("TipToTracker") : nullptr;
  return tip ? tip->GetAttribute("EMTrust.State") : nullptr;
}

}  // namespace

void qSlicerEMTrustStartup::InstallFromEnvironment(qSlicerAbstractCoreModule* module) {
  if (!Flag("EMTRUST_SLICER_START") && qEnvironmentVariableIsEmpty("EMTRUST_SLICER_SNAPSHOT")) {
    return;
  }
  new qSlicerEMTrustStartup(module);  // a child of the module
}

qSlicerEMTrustStartup::qSlicerEMTrustStartup(qSlicerAbstractCoreModule* module)
    : QObject(module),
      module_(module),
      start_(Flag("EMTRUST_SLICER_START")),
      createModels_(Flag("EMTRUST_SLICER_CREATE_MODELS")),
      snapshot_(qEnvironmentVariable("EMTRUST_SLICER_SNAPSHOT")),
      after_s_(qEnvironmentVariable("EMTRUST_SLICER_SNAPSHOT_AFTER_S", "0").toDouble()) {
  connect(qSlicerApplication::application(), SIGNAL(startupCompleted()), this,
          SLOT(onStartupCompleted()));
  connect(&poll_, SIGNAL(timeout()), this, SLOT(poll()));
}

qSlicerEMTrustModuleWidget* qSlicerEMTrustStartup::openPanel() {
  if (qSlicerLayoutManager* layout = qSlicerApplication::application()->layoutManager()) {
    layout->selectModule("EMTrust");
  }
  return dynamic_cast<qSlicerEMTrustModuleWidget*>(module_->widgetRepresentation());
}

void qSlicerEMTrustStartup::onStartupCompleted() {
  // The whole screen for the picture (Slicer's first window, without saved geometry, is small).
  if (QMainWindow* window = qSlicerApplication::application()->mainWindow()) {
    window->setGeometry(window->screen()->availableGeometry());
  }
  // The 3D view large, the slice views below it: the transducer and the B-scan in place.
  if (qSlicerLayoutManager* layout = qSlicerApplication::application()->layoutManager()) {
    layout->setLayout(vtkMRMLLayoutNode::SlicerLayoutConventionalView);
  }
  sinceStart_.start();
  poll_.start(100);
}

// Start waits for the scene given on the command line (Slicer loads it after start-up) to have
// given EMTrust's parameter node its calibration; after kGiveUpAfter_s it starts anyway, to be
// refused naming what is missing.
bool qSlicerEMTrustStartup::startWhenParametersAreThere() {
  vtkMRMLScene* scene = qSlicerApplication::application()->mrmlScene();
  auto* parameters = scene ? vtkMRMLScriptedModuleNode::SafeDownCast(
                                 scene->GetSingletonNode("EMTrust", "vtkMRMLScriptedModuleNode"))
                           : nullptr;
  const bool loaded =
      parameters && !scene->IsImporting() && !parameters->GetParameter("CalibrationPath").empty();
  if (!loaded && sinceStart_.elapsed() / 1000.0 < kGiveUpAfter_s) return false;
  started_ = true;
  qSlicerEMTrustModuleWidget* panel = openPanel();
  QString error = "EMTrust's panel could not be made";
  if (!panel || !panel->start(&error)) {
    qCritical().noquote() << "EMTrust: Start refused:" << error;
    if (!snapshot_.isEmpty()) snapshotAndQuit(1);
    poll_.stop();
    return false;
  }
  if (createModels_) panel->createModels();
  sinceStart_.start();
  return true;
}

void qSlicerEMTrustStartup::poll() {
  if (start_ && !started_ && !startWhenParametersAreThere()) return;
  if (snapshot_.isEmpty()) {
    poll_.stop();
    return;
  }
  const double elapsed_s = sinceStart_.elapsed() / 1000.0;
  const char* state = StateShown(qSlicerApplication::application()->mrmlScene());
  const bool known = state && std::string(state) != "UNKNOWN";
  if (known && !knownState_) sinceKnownState_.start();
  knownState_ = known;
  if (elapsed_s < after_s_) return;
  const bool held = known && sinceKnownState_.elapsed() / 1000.0 >= kStateHeld_s;
  if (!start_) {
    snapshotAndQuit(0);
  } else if (held) {
    // Framing the picture lets Slicer apply what came meanwhile: the state may have changed.
    framePictureOnce();
    QCoreApplication::processEvents();
    state = StateShown(qSlicerApplication::application()->mrmlScene());
    if (state && std::string(state) != "UNKNOWN") {
      snapshotAndQuit(0);
    } else {
      knownState_ = false;
    }
  } else if (elapsed_s >= after_s_ + kGiveUpAfter_s) {
    qCritical().noquote() << "EMTrust: no state held within" << elapsed_s << "s; last state"
                          << (state ? state : "none");
    snapshotAndQuit(1);
  }
}

// The 3D view fitted to what is shown (the transducer models, the B-scan) and the red slice in
// the B-scan's plane, once, so that the picture shows the scene where it is.
void qSlicerEMTrustStartup::framePictureOnce() {
  if (framed_) return;
  framed_ = true;
  qSlicerApplication* app = qSlicerApplication::application();
  qSlicerLayoutManager* layout = app->layoutManager();
  vtkMRMLScene* scene = app->mrmlScene();
  if (!layout || !scene) return;
  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(
      scene->GetFirstNode("Ultrasound", "vtkMRMLScalarVolumeNode"));
  if (bscan && app->applicationLogic() && app->applicationLogic()->GetSelectionNode()) {
    app->applicationLogic()->GetSelectionNode()->SetActiveVolumeID(bscan->GetID());
    app->applicationLogic()->PropagateVolumeSelection(0);
    if (qMRMLSliceWidget* red = layout->sliceWidget("Red")) {
      red->mrmlSliceNode()->RotateToVolumePlane(bscan);
      red->sliceLogic()->FitSliceToAll();
    }
  }
  // The 3D view on EMTrust's models (the transducer, the B-scan), not on all of the scene.
  double shown[6] = {1, -1, 1, -1, 1, -1};
  for (const char* name : {"EMTrustShaft", "EMTrustTip", "EMTrustBScan"}) {
    auto* model = vtkMRMLDisplayableNode::SafeDownCast(scene->GetFirstNodeByName(name));
    double bounds[6];
    if (!model) continue;
    model->GetRASBounds(bounds);
    if (bounds[0] > bounds[1]) continue;
    const bool first = shown[0] > shown[1];
    for (int i = 0; i < 6; i += 2) {
      shown[i] = first ? bounds[i] : std::min(shown[i], bounds[i]);
      shown[i + 1] = first ? bounds[i + 1] : std::max(shown[i + 1], bounds[i + 1]);
    }
  }
  if (qMRMLThreeDWidget* threeD = layout->threeDWidget(0)) {
    vtkRenderer* renderer = threeD->threeDView()->renderer();
    if (shown[0] <= shown[1]) {
      renderer->ResetCamera(shown);
    } else {
      renderer->ResetCamera();
    }
    threeD->threeDView()->forceRender();
  }
  for (const QString& name : layout->sliceViewNames()) {
    if (qMRMLSliceWidget* slice = layout->sliceWidget(name)) slice->sliceView()->forceRender();
  }
}

void qSlicerEMTrustStartup::snapshotAndQuit(int status) {
  poll_.stop();
  if (!framed_) {
    framePictureOnce();
    QCoreApplication::processEvents();
  }
  qSlicerApplication* app = qSlicerApplication::application();
  QString error;
  if (!qSlicerEMTrustSceneReport::WriteSnapshot(snapshot_, app->mainWindow(), module_, &error)) {
    qCritical().noquote() << "EMTrust: snapshot not written:" << error;
    status = 1;
  }
  app->exit(status);
}
