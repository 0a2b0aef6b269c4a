#include "qSlicerEMTrustModuleWidget.h"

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
  emtrust::MrmlModuleCore* core(qSlicerEMTrustModuleWidget* q) const {
    auto* logic = vtkSlicerEMTrustLogic::SafeDownCast(q->logic());
    return logic ? logic->GetCore() : nullptr;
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
  d->timer.start(16);  // about the display's rate: the scene is written once per frame at most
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

void qSlicerEMTrustModuleWidget::startOrStop() {
  Q_D(qSlicerEMTrustModuleWidget);
  emtrust::MrmlModuleCore* core = d->core(this);
  if (!core) return;
  if (core->running()) {
    d->state->setSceneModel(nullptr);
    d->plot->setSceneModel(nullptr);
    d->connection->setSession(nullptr);
    d->settings->setSession(nullptr);
    d->calibration->setSession(nullptr);
    core->Stop();
    d->StartButton->setText("Start");
    return;
  }
  emtrust::ModuleParameters parameters = emtrust::ReadParameters(core->parameterNode());
  parameters.input = d->NodesInputRadio->isChecked() ? emtrust::ModuleParameters::Input::kNodes
                                                     : emtrust::ModuleParameters::Input::kUpstream;
  parameters.upstream = d->UpstreamEdit->text().toStdString();
  emtrust::WriteParameters(parameters, core->parameterNode());
  try {
    core->Start();
  } catch (const std::exception& error) {
    QMessageBox::warning(this, "EMTrust", error.what());
    return;
  }
  d->state->setSceneModel(core->model());
  d->plot->setSceneModel(core->model());
  d->connection->setSession(core->session());
  d->settings->setSession(core->session());
  d->calibration->setSession(core->session());
  qSlicerEMTrustShowThresholds(core->session()->tuning(), d->state, d->plot);
  d->StartButton->setText("Stop");
}

void qSlicerEMTrustModuleWidget::createModels() {
  Q_D(qSlicerEMTrustModuleWidget);
  if (emtrust::MrmlModuleCore* core = d->core(this)) core->CreateModels();
}

void qSlicerEMTrustModuleWidget::update() {
  Q_D(qSlicerEMTrustModuleWidget);
  if (emtrust::MrmlModuleCore* core = d->core(this)) core->Update();
}
