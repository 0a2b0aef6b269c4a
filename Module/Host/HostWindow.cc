#include "HostWindow.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QWindow>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "Host/SimulatorCalibration.h"
#include "IO/Config/PlusConfiguration.h"
#include "Pipeline/OnlineSettings.h"
#include "Pipeline/UpstreamTiming.h"
#include "Scene/SceneModel.h"
#include "Views/qSlicerEMTrustSceneView.h"
#include "Views/qSlicerEMTrustVideoView.h"
#include "qSlicerEMTrustCalibrationWidget.h"
#include "qSlicerEMTrustConnectionWidget.h"
#include "qSlicerEMTrustDistrustPlotWidget.h"
#include "qSlicerEMTrustSettingsWidget.h"
#include "qSlicerEMTrustStateWidget.h"
#include "qSlicerEMTrustThresholds.h"

using emtrust::OnlineSession;
using emtrust::PlusConfiguration;
using emtrust::SceneModel;

class HostWindowPrivate {
 public:
  // Stamped on the epoch scale, as PLUS stamps messages: a value's updatedAt_s less the send
  // stamp of its sample is its latency through the host.
  SceneModel model{[clock = emtrust::HostClock()] { return clock.Now(); }};
  std::unique_ptr<OnlineSession> session;
  std::optional<emtrust::CameraModel> camera;  // the calibration's, for the 3D view's frustum
  qSlicerEMTrustVideoView* video = nullptr;
  qSlicerEMTrustSceneView* scene = nullptr;
  qSlicerEMTrustStateWidget* state = nullptr;
  qSlicerEMTrustDistrustPlotWidget* plot = nullptr;
  qSlicerEMTrustConnectionWidget* connection = nullptr;
  qSlicerEMTrustSettingsWidget* settings = nullptr;
  qSlicerEMTrustCalibrationWidget* calibration = nullptr;
  QLabel* summary = nullptr;
  QTimer dispatchTimer;
  QTimer summaryTimer;
  std::uint64_t dispatches = 0;
  std::optional<emtrust::TrustState> shownState;
  QElapsedTimer shownSince;
};

namespace {

// The calibration the window starts with: the file given, else the simulator's own.
PlusConfiguration StartCalibration(const std::string& path) {
  if (!path.empty()) return PlusConfiguration::Load(path);
  return emtrust::SimulatorCalibration(emtrust::DefaultSimulatorConfig());
}

// The session's options: who adds the device time offsets, said on standard error as `emtrust
// run` says it.
emtrust::SessionOptions SessionOptionsOf(const emtrust::host::HostArguments& arguments,
                                         const PlusConfiguration& calibration) {
  std::optional<PlusConfiguration> deviceSet;
  if (!arguments.upstreamConfig.empty())
    deviceSet = PlusConfiguration::Load(arguments.upstreamConfig);
  // The built-in simulator sends its devices' own time: raw, nothing to warn about.
  const bool simulator =
      arguments.upstream && arguments.upstream->kind == emtrust::UpstreamSpec::Kind::kSimulator;
  const std::optional<emtrust::UpstreamTiming> given =
      simulator ? emtrust::UpstreamTiming::kRaw : arguments.upstreamTiming;
  const emtrust::TimingDecision decision =
      emtrust::DecideUpstreamTiming(calibration, given, deviceSet ? &*deviceSet : nullptr);
  for (const std::string& line : decision.warnings)
    std::fprintf(stderr, "EMTrustHost: %s\n", line.c_str());
  for (const std::string& line : decision.offsets)
    std::fprintf(stderr, "EMTrustHost: %s\n", line.c_str());
  emtrust::SessionOptions options;
  options.upstreamTiming = decision.timing;
  return options;
}

QDockWidget* Dock(QMainWindow* window, const QString& title, QWidget* widget,
                  Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(title);
  dock->setWidget(widget);
  window->addDockWidget(area, dock);
  return dock;
}

// One refresh per frame of the screen the window is on: the UI never draws faster than it shows.
int DisplayInterval_ms(const QWidget* window) {
  const QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
  const double rate_Hz = screen && screen->refreshRate() > 1.0 ? screen->refreshRate() : 60.0;
  return std::max(1, static_cast<int>(1000.0 / rate_Hz));
}

}  // namespace

HostWindow::HostWindow(const emtrust::host::HostArguments& arguments)
    : d_ptr(new HostWindowPrivate) {
  Q_D(HostWindow);
  setWindowTitle("EMTrust");
  setWindowIcon(QIcon(":/Icons/EMTrust.png"));
  const PlusConfiguration calibration = StartCalibration(arguments.calibration);
  d->session = std::make_unique<OnlineSession>(calibration, &d->model,
                                               SessionOptionsOf(arguments, calibration));
  d->camera = emtrust::ReadOnlineSettings(calibration, calibration.sourceName()).camera;

  auto* views = new QSplitter(Qt::Horizontal, this);
  d->video = new qSlicerEMTrustVideoView(views);
  d->scene = new qSlicerEMTrustSceneView(views);
  d->video->setSceneModel(&d->model);
  d->scene->setSceneModel(&d->model);
  d->scene->setCameraModel(d->camera ? &*d->camera : nullptr);
  views->addWidget(d->video);
  views->addWidget(d->scene);
  views->setChildrenCollapsible(false);
  views->setStretchFactor(0, 1);
  views->setStretchFactor(1, 1);
  views->setSizes({800, 800});  // half and half; the stretch factors keep it so
  setCentralWidget(views);

  d->state = new qSlicerEMTrustStateWidget(this);
  d->plot = new qSlicerEMTrustDistrustPlotWidget(this);
  d->plot->setMinimumHeight(150);  // room for the value axes' ticks
  d->connection = new qSlicerEMTrustConnectionWidget(this);
  d->settings = new qSlicerEMTrustSettingsWidget(this);
  d->calibration = new qSlicerEMTrustCalibrationWidget(this);
  d->state->setSceneModel(&d->model);
  d->plot->setSceneModel(&d->model);
  d->connection->setSession(d->session.get());
  d->settings->setSession(d->session.get());
  d->calibration->setSession(d->session.get());
  if (arguments.calibration.empty()) {
    d->calibration->setCalibration(calibration);
  } else {
    d->calibration->loadCalibration(QString::fromStdString(arguments.calibration));
  }
  const auto showThresholds = [d](const emtrust::PipelineTuning& tuning) {
    qSlicerEMTrustShowThresholds(tuning, d->state, d->plot);
  };
  showThresholds(d->session->tuning());
  connect(d->settings, &qSlicerEMTrustSettingsWidget::tuningApplied, this, showThresholds);

  QDockWidget* state = Dock(this, "Trust", d->state, Qt::RightDockWidgetArea);
  QDockWidget* plot = Dock(this, "Distrust", d->plot, Qt::BottomDockWidgetArea);
  QDockWidget* connection = Dock(this, "Connection", d->connection, Qt::RightDockWidgetArea);
  QDockWidget* settings = Dock(this, "Settings", d->settings, Qt::RightDockWidgetArea);
  QDockWidget* calibrationDock = Dock(this, "Calibration", d->calibration, Qt::RightDockWidgetArea);
  tabifyDockWidget(connection, settings);
  tabifyDockWidget(settings, calibrationDock);
  connection->raise();

  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open calibration…", this, &HostWindow::openCalibration, QKeySequence::Open);
  file->addAction("&Save calibration as…", this, &HostWindow::saveCalibration,
                  QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction("Start &recording…", this, &HostWindow::startRecording);
  file->addAction("S&top recording", this, &HostWindow::stopRecording);
  file->addSeparator();
  file->addAction("&Quit", qApp, &QApplication::quit, QKeySequence::Quit);
  QMenu* link = menuBar()->addMenu("&Connection");
  link->addAction("&Connect", d->connection, &qSlicerEMTrustConnectionWidget::connectUpstream);
  link->addAction("&Disconnect", d->connection,
                  &qSlicerEMTrustConnectionWidget::disconnectUpstream);
  link->addAction(connection->toggleViewAction());
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Reset 3D view", this, &HostWindow::resetView);
  view->addSeparator();
  for (QDockWidget* dock : {state, plot, settings, calibrationDock}) {
    view->addAction(dock->toggleViewAction());
  }

  d->model.Observe(emtrust::scene::kStatus, [d](const emtrust::SceneNode& node) {
    if (d->shownState == node.state) return;
    d->shownState = node.state;
    d->shownSince.start();
  });

  d->summary = new QLabel(this);
  statusBar()->addPermanentWidget(d->summary);
  connect(&d->dispatchTimer, &QTimer::timeout, this, &HostWindow::dispatch);
  d->dispatchTimer.start(DisplayInterval_ms(this));
  connect(&d->summaryTimer, &QTimer::timeout, this, [d] {
    const emtrust::SessionStatus status = d->session->status();
    QString text = QString("%1 %2 · %3 EM samples")
                       .arg(ToString(status.upstream))
                       .arg(QString::fromStdString(status.upstreamDescription))
                       .arg(status.evaluatedSamples);
    if (status.listening) text += QString(" · serving on port %1").arg(status.listenPort);
    if (status.recording) {
      text += QString(" · recording %1").arg(QString::fromStdString(status.recordPath));
    }
    d->summary->setText(text);
  });
  d->summaryTimer.start(500);

  if (arguments.listen) {
    d->session->Listen(static_cast<std::uint16_t>(*arguments.listen));
    const emtrust::SessionStatus status = d->session->status();
    std::fprintf(stderr, "EMTrustHost: listening on %s:%u\n", status.listenAddress.c_str(),
                 unsigned(status.listenPort));
  }
  if (arguments.upstream) {
    d->connection->setUpstream(*arguments.upstream);
    d->session->Connect(*arguments.upstream);
  }
  const QScreen* screen = QGuiApplication::primaryScreen();
  resize(screen ? QSize(1600, 1000).boundedTo(screen->availableSize()) : QSize(1600, 1000));
}

HostWindow::~HostWindow() {
  Q_D(HostWindow);
  d->dispatchTimer.stop();
  d->summaryTimer.stop();
  d->session->Disconnect();
  // The widgets observe the model and read the session, which the private part owns: they go
  // before it (QObject would delete them after).
  qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

SceneModel& HostWindow::model() { return d_func()->model; }
OnlineSession& HostWindow::session() { return *d_func()->session; }
std::uint64_t HostWindow::dispatches() const { return d_func()->dispatches; }

double HostWindow::stateHeldFor_s() const {
  const HostWindowPrivate* d = d_func();
  return d->shownState ? d->shownSince.elapsed() / 1000.0 : 0.0;
}

void HostWindow::dispatch() {
  Q_D(HostWindow);
  d->model.DispatchChanges();
  ++d->dispatches;
}

void HostWindow::openCalibration() {
  Q_D(HostWindow);
  const QString path = QFileDialog::getOpenFileName(this, "Open calibration", QString(),
                                                    "PLUS configuration (*.xml)");
  if (!path.isEmpty()) d->calibration->loadCalibration(path);
}

void HostWindow::saveCalibration() {
  Q_D(HostWindow);
  const QString path = QFileDialog::getSaveFileName(this, "Save calibration", QString(),
                                                    "PLUS configuration (*.xml)");
  if (!path.isEmpty()) d->calibration->saveCalibration(path);
}

void HostWindow::startRecording() {
  Q_D(HostWindow);
  const QString path = QFileDialog::getSaveFileName(this, "Record to", "EMTrust.igs.mha",
                                                    "PLUS sequence file (*.igs.mha)");
  if (path.isEmpty()) return;
  try {
    d->session->StartRecording(path.toStdString());
  } catch (const std::exception& error) {
    statusBar()->showMessage(QString("Not recording: %1").arg(error.what()), 10000);
  }
}

void HostWindow::stopRecording() { d_func()->session->StopRecording(); }

void HostWindow::resetView() { d_func()->scene->resetView(); }

namespace {

nlohmann::json RectIn(const QWidget* window, const QWidget* widget) {
  const QPoint topLeft = widget->mapTo(window, QPoint(0, 0));
  return {topLeft.x(), topLeft.y(), widget->width(), widget->height()};
}

}  // namespace

bool HostWindow::saveScreenshot(const QString& path) {
  Q_D(HostWindow);
  // What the screen shows, GL views included (a widget grab may miss what OpenGL drew).
  QScreen* screen = windowHandle() ? windowHandle()->screen() : QGuiApplication::primaryScreen();
  const QPixmap shot = screen ? screen->grabWindow(winId()) : grab();
  const emtrust::SessionStatus status = d->session->status();
  nlohmann::json layout = {{"Window", {0, 0, width(), height()}},
                           {"State", d->shownState ? ToString(*d->shownState) : "none"},
                           {"StateHeld_s", stateHeldFor_s()},
                           {"Dispatches", d->dispatches},
                           {"EvaluatedSamples", status.evaluatedSamples},
                           {"Widgets",
                            {{"Trust", RectIn(this, d->state)},
                             {"Distrust", RectIn(this, d->plot)},
                             {"Video", RectIn(this, d->video)},
                             {"Scene", RectIn(this, d->scene)}}}};
  std::ofstream json(path.toStdString() + ".json");
  json << layout.dump(2) << "\n";
  if (shot.isNull() || !shot.save(path, "PNG") || !json) {
    std::fprintf(stderr, "EMTrustHost: could not save the screenshot %s\n",
                 path.toLocal8Bit().constData());
    return false;
  }
  std::fprintf(stderr, "EMTrustHost: screenshot %s (%d×%d)\n", path.toLocal8Bit().constData(),
               shot.width(), shot.height());
  return true;
}
