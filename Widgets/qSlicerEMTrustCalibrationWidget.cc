#include "qSlicerEMTrustCalibrationWidget.h"

#include <QFileDialog>
#include <QFontDatabase>
#include <QTimer>
#include <QTreeWidget>
#include <optional>

#include "Host/OnlineSession.h"
#include "IO/Config/CalibrationSummary.h"
#include "Pipeline/HandEyeCapture.h"
#include "ui_qSlicerEMTrustCalibrationWidget.h"

using emtrust::HandEyeCapture;
using emtrust::PlusConfiguration;

namespace {

constexpr int kStatusInterval_ms = 100;

QString Text(const std::string& text) { return QString::fromStdString(text); }

}  // namespace

class qSlicerEMTrustCalibrationWidgetPrivate : public Ui_qSlicerEMTrustCalibrationWidget {
  Q_DECLARE_PUBLIC(qSlicerEMTrustCalibrationWidget)

 public:
  explicit qSlicerEMTrustCalibrationWidgetPrivate(qSlicerEMTrustCalibrationWidget& object)
      : q_ptr(&object) {}

  void setupUi();
  void showContents();
  void showMessage(const QString& text, bool error);
  void showStations();
  void updateButtons();

  qSlicerEMTrustCalibrationWidget* q_ptr;
  PlusConfiguration configuration;
  QString path;
  emtrust::OnlineSession* session = nullptr;
  std::shared_ptr<HandEyeCapture> capture;
  bool capturing = false;
  int stationsShown = -1;
  std::optional<emtrust::HandEyeCaptureResult> result;
  QTimer statusTimer;
};

void qSlicerEMTrustCalibrationWidgetPrivate::setupUi() {
  Q_Q(qSlicerEMTrustCalibrationWidget);
  Ui_qSlicerEMTrustCalibrationWidget::setupUi(q);
  QFont bold = hintLabel->font();
  bold.setBold(true);
  hintLabel->setFont(bold);
  statusTimer.setInterval(kStatusInterval_ms);
  QObject::connect(&statusTimer, &QTimer::timeout, q,
                   &qSlicerEMTrustCalibrationWidget::updateCaptureStatus);
  QObject::connect(loadButton, &QPushButton::clicked, q,
                   &qSlicerEMTrustCalibrationWidget::onLoadClicked);
  QObject::connect(saveButton, &QPushButton::clicked, q,
                   &qSlicerEMTrustCalibrationWidget::onSaveClicked);
  QObject::connect(startButton, &QPushButton::clicked, q,
                   &qSlicerEMTrustCalibrationWidget::startCapture);
  QObject::connect(stopButton, &QPushButton::clicked, q,
                   &qSlicerEMTrustCalibrationWidget::stopCapture);
  QObject::connect(clearButton, &QPushButton::clicked, q,
                   &qSlicerEMTrustCalibrationWidget::clearCapture);
  QObject::connect(solveButton, &QPushButton::clicked, q, &qSlicerEMTrustCalibrationWidget::solve);
  QObject::connect(applyButton, &QPushButton::clicked, q, &qSlicerEMTrustCalibrationWidget::apply);
}

// Fills the tree from the calibration, each calibration's name over its value; an invalid one
// leaves it empty with the reason shown.
void qSlicerEMTrustCalibrationWidgetPrivate::showContents() {
  contentsTree->clear();
  std::vector<emtrust::CalibrationItem> items;
  try {
    items = emtrust::SummarizeCalibration(configuration);
  } catch (const std::exception& error) {
    showMessage(QString::fromUtf8(error.what()), true);
    return;
  }
  QFont name = contentsTree->font();
  name.setBold(true);
  const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  QFont missing = contentsTree->font();
  missing.setItalic(true);
  for (const emtrust::CalibrationItem& item : items) {
    auto* title = new QTreeWidgetItem(contentsTree, {Text(item.name)});
    title->setFont(0, name);
    auto* value = new QTreeWidgetItem(title, {Text(item.value)});
    value->setFont(0, item.calibrated ? fixed : missing);
    if (!item.calibrated) value->setForeground(0, contentsTree->palette().mid());
  }
  contentsTree->expandAll();
}

void qSlicerEMTrustCalibrationWidgetPrivate::showMessage(const QString& text, bool error) {
  messageLabel->setText(text);
  messageLabel->setStyleSheet(error ? "color: #b00020;" : "");
}

void qSlicerEMTrustCalibrationWidgetPrivate::showStations() {
  const std::vector<emtrust::CapturedStation> stations =
      capture ? capture->stations() : std::vector<emtrust::CapturedStation>();
  stationList->clear();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    stationList->addItem(Text(emtrust::Describe(stations[i], int(i) + 1)));
  }
  stationList->scrollToBottom();
  stationsShown = int(stations.size());
}

void qSlicerEMTrustCalibrationWidgetPrivate::updateButtons() {
  startButton->setEnabled(session != nullptr && !capturing);
  stopButton->setEnabled(capturing);
  clearButton->setEnabled(capture != nullptr);
  solveButton->setEnabled(capture != nullptr && stationsShown > 0);
  applyButton->setEnabled(result.has_value());
}

qSlicerEMTrustCalibrationWidget::qSlicerEMTrustCalibrationWidget(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustCalibrationWidgetPrivate(*this)) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  d->setupUi();
  d->showContents();
  updateCaptureStatus();
}

qSlicerEMTrustCalibrationWidget::~qSlicerEMTrustCalibrationWidget() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->capturing && d->session != nullptr) d->session->SetHandEyeCapture(nullptr);
}

void qSlicerEMTrustCalibrationWidget::setSession(emtrust::OnlineSession* session) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->capturing) stopCapture();
  d->session = session;
  d->updateButtons();
}

void qSlicerEMTrustCalibrationWidget::setCapture(std::shared_ptr<HandEyeCapture> capture) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->capturing) stopCapture();
  d->capture = std::move(capture);
  d->result.reset();
  d->resultLabel->clear();
  d->stationsShown = -1;
  if (d->capture) {
    d->statusTimer.start();
  } else {
    d->statusTimer.stop();
  }
  updateCaptureStatus();
}

std::shared_ptr<HandEyeCapture> qSlicerEMTrustCalibrationWidget::capture() const {
  Q_D(const qSlicerEMTrustCalibrationWidget);
  return d->capture;
}

const PlusConfiguration& qSlicerEMTrustCalibrationWidget::calibration() const {
  Q_D(const qSlicerEMTrustCalibrationWidget);
  return d->configuration;
}

QString qSlicerEMTrustCalibrationWidget::calibrationPath() const {
  Q_D(const qSlicerEMTrustCalibrationWidget);
  return d->path;
}

bool qSlicerEMTrustCalibrationWidget::loadCalibration(const QString& path) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  try {
    PlusConfiguration loaded = PlusConfiguration::Load(path.toStdString());
    emtrust::SummarizeCalibration(loaded);  // refused here, before it replaces the current one
    d->configuration = std::move(loaded);
  } catch (const std::exception& error) {
    d->showMessage(QString::fromUtf8(error.what()), true);
    return false;
  }
  d->path = path;
  d->filePathEdit->setText(path);
  d->showContents();
  if (d->session == nullptr) {
    d->showMessage(tr("Loaded %1").arg(path), false);
    return true;
  }
  try {
    d->session->SetCalibration(d->configuration);
  } catch (const std::exception& error) {
    d->showMessage(tr("Loaded %1; the session keeps its calibration: %2")
                       .arg(path, QString::fromUtf8(error.what())),
                   true);
    return true;
  }
  d->showMessage(tr("Loaded %1; the session runs with it").arg(path), false);
  return true;
}

void qSlicerEMTrustCalibrationWidget::setCalibration(const PlusConfiguration& calibration) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  try {
    d->configuration = PlusConfiguration::Parse(calibration.ToString(), calibration.sourceName());
  } catch (const std::exception& error) {
    d->showMessage(QString::fromUtf8(error.what()), true);
    return;
  }
  d->path.clear();
  d->filePathEdit->clear();
  d->showContents();
  d->showMessage(
      tr("The session's calibration (%1)").arg(QString::fromStdString(calibration.sourceName())),
      false);
}

bool qSlicerEMTrustCalibrationWidget::saveCalibration(const QString& path) {
  Q_D(qSlicerEMTrustCalibrationWidget);
  try {
    d->configuration.Save(path.toStdString());
  } catch (const std::exception& error) {
    d->showMessage(QString::fromUtf8(error.what()), true);
    return false;
  }
  d->path = path;
  d->filePathEdit->setText(path);
  d->showMessage(tr("Saved %1").arg(path), false);
  return true;
}

void qSlicerEMTrustCalibrationWidget::onLoadClicked() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load calibration"), calibrationPath(),
                                                    tr("PLUS configuration (*.xml)"));
  if (!path.isEmpty()) loadCalibration(path);
}

void qSlicerEMTrustCalibrationWidget::onSaveClicked() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save calibration"), calibrationPath(),
                                                    tr("PLUS configuration (*.xml)"));
  if (!path.isEmpty()) saveCalibration(path);
}

void qSlicerEMTrustCalibrationWidget::clearCapture() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->capture) d->capture->Clear();
  d->result.reset();
  d->resultLabel->clear();
  updateCaptureStatus();
}

bool qSlicerEMTrustCalibrationWidget::solve() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  d->result.reset();
  if (!d->capture) return false;
  try {
    d->result = d->capture->Solve();
    d->resultLabel->setText(Text(emtrust::Describe(*d->result)));
    d->resultLabel->setStyleSheet("");
  } catch (const std::exception& error) {
    d->resultLabel->setText(QString::fromUtf8(error.what()));
    d->resultLabel->setStyleSheet("color: #b00020;");
  }
  d->updateButtons();
  return d->result.has_value();
}

void qSlicerEMTrustCalibrationWidget::updateCaptureStatus() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (!d->capture) {
    d->stationsLabel->setText(tr("no capture"));
    d->axisSpreadLabel->clear();
    d->holdLabel->clear();
    d->captureProgress->setValue(0);
    d->hintLabel->setText(d->session ? tr("Start to collect stations from the live streams")
                                     : tr("Connect a session to collect stations"));
    d->stationList->clear();
    d->stationsShown = 0;
    d->updateButtons();
    return;
  }
  const emtrust::HandEyeCaptureStatus status = d->capture->status();
  d->stationsLabel->setText(tr("%1 of %2").arg(status.stations).arg(status.targetStations));
  d->axisSpreadLabel->setText(tr("%1° (at least %2°)")
                                  .arg(status.axisSpread_deg, 0, 'f', 1)
                                  .arg(status.minAxisSpread_deg, 0, 'f', 0));
  d->holdLabel->setText(
      status.holding
          ? tr("still for %1 of %2 s").arg(status.held_s, 0, 'f', 1).arg(status.hold_s, 0, 'f', 1)
          : tr("moving"));
  d->captureProgress->setValue(int(std::lround(100.0 * status.progress)));
  d->hintLabel->setText(Text(status.hint));
  if (status.stations != d->stationsShown) d->showStations();
  d->updateButtons();
}

bool qSlicerEMTrustCalibrationWidget::startCapture() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->session == nullptr) {
    d->showMessage(tr("No session: connect to the live streams first"), true);
    return false;
  }
  std::shared_ptr<HandEyeCapture> capture;
  try {
    capture = std::make_shared<HandEyeCapture>(emtrust::CaptureOptionsFor(d->configuration));
  } catch (const std::exception& error) {
    d->showMessage(QString::fromUtf8(error.what()), true);
    return false;
  }
  setCapture(capture);
  d->session->SetHandEyeCapture(capture);
  d->capturing = true;
  d->updateButtons();
  return true;
}

void qSlicerEMTrustCalibrationWidget::stopCapture() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (d->capturing && d->session != nullptr) d->session->SetHandEyeCapture(nullptr);
  d->capturing = false;
  updateCaptureStatus();
}

// The result goes into a copy first: a calibration the session refuses is not kept.
bool qSlicerEMTrustCalibrationWidget::apply() {
  Q_D(qSlicerEMTrustCalibrationWidget);
  if (!d->result || !d->capture) return false;
  try {
    PlusConfiguration updated =
        PlusConfiguration::Parse(d->configuration.ToString(), d->configuration.sourceName());
    emtrust::WriteHandEyeResult(d->result->handEye, d->capture->options().solve, &updated);
    if (d->session != nullptr) d->session->SetCalibration(updated);
    d->configuration = std::move(updated);
  } catch (const std::exception& error) {
    d->showMessage(tr("Not applied: %1").arg(QString::fromUtf8(error.what())), true);
    return false;
  }
  d->showContents();
  d->showMessage(d->session != nullptr
                     ? tr("Applied: the session runs with the new X, Y and threshold (not saved)")
                     : tr("Applied the hand-eye result to the calibration (not saved yet)"),
                 false);
  return true;
}
