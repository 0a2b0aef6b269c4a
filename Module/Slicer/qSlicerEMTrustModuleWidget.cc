#include "qSlicerEMTrustModuleWidget.h"

#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>

#include <QFileDialog>
#include <QMessageBox>
#include <QTimer>

#include "Host/OnlineSession.h"
#include "MRML/MrmlModuleCore.h"
#include "MRML/MrmlParameters.h"
#include "qSlicerEMTrustCalibrationWidget.h"
#include "qSlicerEMTrustConnectionWidget.h"
#include "qSlicerEMTrustDistrustPlotWidget.h"
#include "qSlicerEMTrustSettingsWidget.h"
#include "qSlicerEMTrustStateWidget.h"
#include "qSlicerEMTrustThresholds.h"
#include "ui_qSlicerEMTrustModuleWidget.h"
#include "vtkSlicerEMTrustLogic.h"

class qSlicerEMTrustModuleWidgetPrivate : public Ui_qSlicerEMTrustModuleWidget {
 public:
  emtrust::MrmlModuleCore* core(const qSlicerEMTrustModuleWidget* q) const {
    auto* logic = vtkSlicerEMTrustLogic::SafeDownCast(q->logic());
    return logic ? logic->GetCore() : nullptr;
  }
  void attach(emtrust::MrmlModuleCore* core) {
    emtrust::SceneModel* model = core ? core->model() : nullptr;
    emtrust::OnlineSession* session = core ? core->session() : nullptr;
    state->setSceneModel(model);
    plot->setSceneModel(model);
    connection->setSession(session);
    settings->setSession(session);
    calibration->setSession(session);
    if (session) {
      qSlicerEMTrustShowThresholds(session->tuning(), state, plot);
    }
    StartButton->setText(session ? "Stop" : "Start");
  }
  qSlicerEMTrustConnectionWidget* connection = nullptr;
  qSlicerEMTrustStateWidget* state = nullptr;
  qSlicerEMTrustDistrustPlotWidget* plot = nullptr;
  qSlicerEMTrustSettingsWidget* settings = nullptr;
  qSlicerEMTrustCalibrationWidget* calibration = nullptr;
  QTimer timer;
};

qSlicerEMTrustModuleWidget::qSlicerEMTrustModuleWidget(QWidget* parent)
    : Superclass(parent), d_ptr(new qSlicerEMTrustModuleWidgetPrivate) {}

qSlicerEMTrustModuleWidget::~qSlicerEMTrustModuleWidget() = default;

void qSlicerEMTrustModuleWidget::setup() {
  Q_D(qSlicerEMTrustModuleWidget);
  d->setupUi(this);
  this->Superclass::setup();
  d->connection = new qSlicerEMTrustConnectionWidget(d->StreamsGroup);
  d->StreamsGroup->layout()->addWidget(d->connection);
  d->state = new qSlicerEMTrustStateWidget(d->StateGroup);
  d->StateGroup->layout()->addWidget(d->state);
  d->plot = new qSlicerEMTrustDistrustPlotWidget(d->PlotGroup);
  d->PlotGroup->layout()->addWidget(d->plot);
  d->settings = new qSlicerEMTrustSettingsWidget(d->SettingsGroup);
  d->SettingsGroup->layout()->addWidget(d->settings);
  d->calibration = new qSlicerEMTrustCalibrationWidget(d->CalibrationGroup);
  d->CalibrationGroup->layout()->addWidget(d->calibration);
  connect(d->LoadCalibrationButton, SIGNAL(clicked()), this, SLOT(loadCalibration()));
  connect(d->StartButton, SIGNAL(clicked()), this, SLOT(startOrStop()));
  connect(d->CreateModelsButton, SIGNAL(clicked()), this, SLOT(createModels()));
  connect(&d->timer, SIGNAL(timeout()), this, SLOT(update()));
  // The settings go into the parameter node too, so that they are saved with the scene.
  connect(d->settings, &qSlicerEMTrustSettingsWidget::tuningApplied, this,
          [this](const emtrust::PipelineTuning& tuning) {
            Q_D(qSlicerEMTrustModuleWidget);
            emtrust::MrmlModuleCore* core = d->core(this);
            if (!core) return;
            emtrust::ModuleParameters parameters = emtrust::ReadParameters(core->parameterNode());
            parameters.tuning = tuning;
            emtrust::WriteParameters(parameters, core->parameterNode());
            qSlicerEMTrustShowThresholds(tuning, d->state, d->plot);
          });
  qvtkConnect(this->logic(), vtkSlicerEMTrustLogic::SessionStoppingEvent, this,
              SLOT(detachSession()));
  // A scene loaded or closed brings its own parameter node.
  qvtkConnect(this->logic(), vtkSlicerEMTrustLogic::ParametersChangedEvent, this,
              SLOT(updateFromParameterNode()));
  d->timer.start(16);  // about the display's rate: the scene is written once per frame at most
  this->updateFromParameterNode();
}

void qSlicerEMTrustModuleWidget::enter() {
  this->Superclass::enter();
  this->updateFromParameterNode();
}

void qSlicerEMTrustModuleWidget::updateFromParameterNode() {
  Q_D(qSlicerEMTrustModuleWidget);
  emtrust::MrmlModuleCore* core = d->core(this);
  if (!core) return;
  emtrust::ModuleParameters parameters;
  try {
    parameters = emtrust::ReadParameters(core->parameterNode());
  } catch (const std::exception& error) {
    d->CalibrationPathLabel->setText(QString::fromStdString(error.what()));
    return;
  }
  const bool nodes = parameters.input == emtrust::ModuleParameters::Input::kNodes;
  d->NodesInputRadio->setChecked(nodes);
  d->UpstreamInputRadio->setChecked(!nodes);
  d->UpstreamEdit->setText(QString::fromStdString(parameters.upstream));
  d->CalibrationPathLabel->setText(parameters.calibrationPath.empty()
                                       ? QString("no calibration file")
                                       : QString::fromStdString(parameters.calibrationPath));
}

void qSlicerEMTrustModuleWidget::loadCalibration() {
  Q_D(qSlicerEMTrustModuleWidget);
  emtrust::MrmlModuleCore* core = d->core(this);
  if (!core) return;
  const QString path = QFileDialog::getOpenFileName(this, "EMTrust calibration", QString(),
                                                    "PLUS configuration (*.xml)");
  if (path.isEmpty()) return;
  emtrust::ModuleParameters parameters = emtrust::ReadParameters(core->parameterNode());
  parameters.calibrationPath = path.toStdString();
  emtrust::WriteParameters(parameters, core->parameterNode());
  d->CalibrationPathLabel->setText(path);
}

bool qSlicerEMTrustModuleWidget::start(QString* error) {
  Q_D(qSlicerEMTrustModuleWidget);
  emtrust::MrmlModuleCore* core = d->core(this);
  if (!core) {
    *error = "EMTrust's logic has no scene";
    return false;
  }
  try {
    emtrust::ModuleParameters parameters = emtrust::ReadParameters(core->parameterNode());
    parameters.input = d->NodesInputRadio->isChecked()
                           ? emtrust::ModuleParameters::Input::kNodes
                           : emtrust::ModuleParameters::Input::kUpstream;
    parameters.upstream = d->UpstreamEdit->text().toStdString();
    emtrust::WriteParameters(parameters, core->parameterNode());
    core->Start();
  } catch (const std::exception& failure) {
    *error = QString::fromStdString(failure.what());
    return false;
  }
  d->attach(core);
  return true;
}

void qSlicerEMTrustModuleWidget::stop() {
  Q_D(qSlicerEMTrustModuleWidget);
  d->attach(nullptr);
  if (emtrust::MrmlModuleCore* core = d->core(this)) core->Stop();
}

bool qSlicerEMTrustModuleWidget::isRunning() const {
  Q_D(const qSlicerEMTrustModuleWidget);
  emtrust::MrmlModuleCore* core = d->core(this);
  return core && core->running();
}

void qSlicerEMTrustModuleWidget::startOrStop() {
  if (this->isRunning()) {
    this->stop();
    return;
  }
  QString error;
  if (!this->start(&error)) QMessageBox::warning(this, "EMTrust", error);
}

void qSlicerEMTrustModuleWidget::detachSession() {
  Q_D(qSlicerEMTrustModuleWidget);
  d->attach(nullptr);
}

void qSlicerEMTrustModuleWidget::createModels() {
  Q_D(qSlicerEMTrustModuleWidget);
  if (emtrust::MrmlModuleCore* core = d->core(this)) core->CreateModels();
}

void qSlicerEMTrustModuleWidget::update() {
  Q_D(qSlicerEMTrustModuleWidget);
  if (emtrust::MrmlModuleCore* core = d->core(this)) core->Update();
}
