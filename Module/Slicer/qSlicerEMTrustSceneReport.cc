#include "qSlicerEMTrustSceneReport.h"

#include <ctkWidgetsUtils.h>
#include <qSlicerAbstractCoreModule.h>
#include <qSlicerApplication.h>
#include <qSlicerModuleManager.h>
#include <vtkMRMLScene.h>

#include <QFile>
#include <QImage>
#include <QWidget>
#include <nlohmann/json.hpp>

#include "MRML/MrmlModuleCore.h"
#include "MRML/MrmlParameters.h"
#include "MRML/MrmlSceneReport.h"
#include "vtkSlicerEMTrustLogic.h"

namespace {

std::string Text(const QString& text) { return text.toStdString(); }

nlohmann::json InputReport(qSlicerAbstractCoreModule* module) {
  auto* logic = vtkSlicerEMTrustLogic::SafeDownCast(module->logic());
  emtrust::MrmlModuleCore* core = logic ? logic->GetCore() : nullptr;
  nlohmann::json input = {{"Input", "None"}};
  if (!core || !core->running()) return input;
  const emtrust::ModuleParameters parameters = emtrust::ReadParameters(core->parameterNode());
  if (const emtrust::MrmlNodeInput* nodes = core->nodeInput()) {
    input["Input"] = "OpenIGTLinkIF";
    input["InputMessagesForwarded"] = nodes->forwarded();
    input["InputMessagesStampedBySender"] = nodes->messageStamped();
    input["InputMessagesSkipped"] = nodes->skipped();
  } else {
    input["Input"] = "Client " + parameters.upstream;
  }
  input["CalibrationPath"] = parameters.calibrationPath;
  return input;
}

}  // namespace

bool qSlicerEMTrustSceneReport::WriteSnapshot(const QString& path, QWidget* window,
                                              qSlicerAbstractCoreModule* module, QString* error) {
  qSlicerApplication* app = qSlicerApplication::application();
  nlohmann::json report = {{"Application", Text(app->applicationName())},
                           {"Version", Text(app->applicationVersion())},
                           {"Revision", Text(app->revision())}};
  nlohmann::json modules = nlohmann::json::array();
  for (const QString& name : app->moduleManager()->modulesNames()) modules.push_back(Text(name));
  report["Modules"] = modules;
  report["ModulePath"] = Text(module->path());
  report.update(InputReport(module));
  vtkMRMLScene* scene = app->mrmlScene();
  vtkMRMLNode* tip = scene->GetFirstNodeByName("TipToTracker");
  const char* state = tip ? tip->GetAttribute("EMTrust.State") : nullptr;
  report["State"] = state ? state : "none";
  if (window) {
    const QImage image = ctk::grabWidget(window);
    if (image.isNull() || !image.save(path, "PNG")) {
      *error = "cannot write the screenshot " + path;
      return false;
    }
    report["Screenshot"] = {
        {"File", Text(path)}, {"Width", image.width()}, {"Height", image.height()}};
  }
  report["Nodes"] = emtrust::SceneNodesReport(scene);
  QFile file(path + ".json");
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    *error = "cannot write " + file.fileName();
    return false;
  }
  file.write(QByteArray::fromStdString(report.dump(2)));
  return true;
}
