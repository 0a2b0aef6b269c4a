#include "qSlicerEMTrustConnectionWidget.h"

#include <QHeaderView>
#include <QTimer>
#include <exception>

#include "Simulation/World/Scenario.h"
#include "qSlicerEMTrustResources.h"
#include "ui_qSlicerEMTrustConnectionWidget.h"

namespace {

enum Column { kName, kType, kMessages, kRate, kAge, kColumns };

}  // namespace

class qSlicerEMTrustConnectionWidgetPrivate : public Ui_qSlicerEMTrustConnectionWidget {
 public:
  explicit qSlicerEMTrustConnectionWidgetPrivate(qSlicerEMTrustConnectionWidget& object)
      : q(object) {}

  void setupUi();
  void enableSources();
  void listen(bool on);
  void showStatus(const emtrust::SessionStatus& status);
  void showStreams(const std::vector<emtrust::StreamStatus>& streams);
  void setCell(int row, int column, const QString& text);
  void fail(const std::exception& error);

  qSlicerEMTrustConnectionWidget& q;
  emtrust::OnlineSession* session = nullptr;
  // The device set's other servers (the video's port) from setUpstream, kept with the form's.
  std::vector<emtrust::UpstreamSpec::Server> moreServers;
  QTimer timer;
};

void qSlicerEMTrustConnectionWidgetPrivate::setupUi() {
  Ui_qSlicerEMTrustConnectionWidget::setupUi(&q);
  for (const std::string& name : emtrust::world::ScenarioNames()) {
    scenarioComboBox->addItem(QString::fromStdString(name));
  }
  streamTable->setColumnCount(kColumns);
  QHeaderView* header = streamTable->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  header->setSectionResizeMode(kName, QHeaderView::Stretch);
  const int row_px = streamTable->fontMetrics().height() + 4;
  streamTable->verticalHeader()->setMinimumSectionSize(row_px);
  streamTable->verticalHeader()->setDefaultSectionSize(row_px);
  timer.setInterval(qSlicerEMTrustConnectionWidget::kRefreshInterval_ms);
  QObject::connect(&timer, &QTimer::timeout, &q, &qSlicerEMTrustConnectionWidget::refreshStatus);
  QObject::connect(connectButton, &QPushButton::clicked, &q,
                   &qSlicerEMTrustConnectionWidget::connectUpstream);
  QObject::connect(disconnectButton, &QPushButton::clicked, &q,
                   &qSlicerEMTrustConnectionWidget::disconnectUpstream);
  QObject::connect(igtlRadioButton, &QRadioButton::toggled, &q, [this] { enableSources(); });
  QObject::connect(listenCheckBox, &QCheckBox::toggled, &q, [this](bool on) { listen(on); });
}

void qSlicerEMTrustConnectionWidgetPrivate::enableSources() {
  const bool igtl = igtlRadioButton->isChecked();
  for (QWidget* widget : {static_cast<QWidget*>(hostLineEdit), static_cast<QWidget*>(portSpinBox),
                          static_cast<QWidget*>(hostCaption), static_cast<QWidget*>(portCaption)}) {
    widget->setEnabled(igtl);
  }
  for (QWidget* widget :
       {static_cast<QWidget*>(scenarioComboBox), static_cast<QWidget*>(seedSpinBox),
        static_cast<QWidget*>(scenarioCaption), static_cast<QWidget*>(seedCaption)}) {
    widget->setEnabled(!igtl);
  }
}

void qSlicerEMTrustConnectionWidgetPrivate::listen(bool on) {
  if (!session) return;
  try {
    if (on) {
      session->Listen(static_cast<std::uint16_t>(listenPortSpinBox->value()));
    } else {
      session->StopListening();
    }
    errorLabel->clear();
  } catch (const std::exception& error) {
    fail(error);
  }
  q.refreshStatus();
}

void qSlicerEMTrustConnectionWidgetPrivate::fail(const std::exception& error) {
  errorLabel->setText(QString::fromStdString(error.what()));
}

void qSlicerEMTrustConnectionWidgetPrivate::showStatus(const emtrust::SessionStatus& status) {
  QString link = QString::fromUtf8(emtrust::ToString(status.upstream));
  if (!status.upstreamDescription.empty()) {
    link += QString::fromUtf8(" · ") + QString::fromStdString(status.upstreamDescription);
  }
  linkStateLabel->setText(link);
  connectionsLabel->setText(QString::number(status.connections));
  lastErrorLabel->setText(QString::fromStdString(status.lastError));
  disconnectButton->setEnabled(status.upstream != emtrust::LinkState::kIdle);
  showStreams(status.streams);

  const QSignalBlocker block(listenCheckBox);
  listenCheckBox->setChecked(status.listening);
  listenPortSpinBox->setEnabled(session && !status.listening);
  if (status.listening) {
    const QString clients =
        status.downstreamClients == 1
            ? qSlicerEMTrustConnectionWidget::tr("1 client")
            : qSlicerEMTrustConnectionWidget::tr("%1 clients").arg(status.downstreamClients);
    listenStatusLabel->setText(qSlicerEMTrustConnectionWidget::tr("listening on %1:%2 · %3")
                                   .arg(QString::fromStdString(status.listenAddress))
                                   .arg(status.listenPort)
                                   .arg(clients));
  } else {
    listenStatusLabel->setText(qSlicerEMTrustConnectionWidget::tr("not serving"));
  }
}

void qSlicerEMTrustConnectionWidgetPrivate::showStreams(
    const std::vector<emtrust::StreamStatus>& streams) {
  streamTable->setRowCount(static_cast<int>(streams.size()));
  for (int row = 0; row < static_cast<int>(streams.size()); ++row) {
    const emtrust::StreamStatus& stream = streams[static_cast<std::size_t>(row)];
    setCell(row, kName, QString::fromStdString(stream.name));
    setCell(row, kType, QString::fromStdString(stream.type));
    setCell(row, kMessages, QString::number(stream.messages));
    setCell(row, kRate, QString::number(stream.rate_Hz, 'f', 1));
    setCell(row, kAge, QString::number(stream.age_s, 'f', 2));
  }
}

void qSlicerEMTrustConnectionWidgetPrivate::setCell(int row, int column, const QString& text) {
  QTableWidgetItem* item = streamTable->item(row, column);
  if (!item) {
    item = new QTableWidgetItem;
    if (column != kName && column != kType)
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    streamTable->setItem(row, column, item);
  }
  item->setText(text);
}

qSlicerEMTrustConnectionWidget::qSlicerEMTrustConnectionWidget(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustConnectionWidgetPrivate(*this)) {
  Q_D(qSlicerEMTrustConnectionWidget);
  qSlicerEMTrustInitResources();
  d->setupUi();
  setUpstream(emtrust::UpstreamSpec{});
  setSession(nullptr);
}

qSlicerEMTrustConnectionWidget::~qSlicerEMTrustConnectionWidget() = default;

void qSlicerEMTrustConnectionWidget::setSession(emtrust::OnlineSession* session) {
  Q_D(qSlicerEMTrustConnectionWidget);
  d->session = session;
  d->errorLabel->clear();
  for (QWidget* widget :
       {static_cast<QWidget*>(d->connectButton), static_cast<QWidget*>(d->listenCheckBox)}) {
    widget->setEnabled(session != nullptr);
  }
  if (session) {
    d->timer.start();
  } else {
    d->timer.stop();
  }
  refreshStatus();
}

emtrust::OnlineSession* qSlicerEMTrustConnectionWidget::session() const {
  Q_D(const qSlicerEMTrustConnectionWidget);
  return d->session;
}

emtrust::UpstreamSpec qSlicerEMTrustConnectionWidget::upstream() const {
  Q_D(const qSlicerEMTrustConnectionWidget);
  emtrust::UpstreamSpec spec;
  spec.kind = d->igtlRadioButton->isChecked() ? emtrust::UpstreamSpec::Kind::kIgtl
                                              : emtrust::UpstreamSpec::Kind::kSimulator;
  spec.host = d->hostLineEdit->text().trimmed().toStdString();
  spec.port = static_cast<std::uint16_t>(d->portSpinBox->value());
  spec.scenario = d->scenarioComboBox->currentText().toStdString();
  spec.seed = static_cast<std::uint64_t>(d->seedSpinBox->value());
  spec.moreServers = d->moreServers;
  return spec;
}

void qSlicerEMTrustConnectionWidget::setUpstream(const emtrust::UpstreamSpec& upstream) {
  Q_D(qSlicerEMTrustConnectionWidget);
  const bool igtl = upstream.kind == emtrust::UpstreamSpec::Kind::kIgtl;
  d->igtlRadioButton->setChecked(igtl);
  d->simulatorRadioButton->setChecked(!igtl);
  d->hostLineEdit->setText(QString::fromStdString(upstream.host));
  d->portSpinBox->setValue(upstream.port);
  d->scenarioComboBox->setCurrentText(QString::fromStdString(upstream.scenario));
  d->seedSpinBox->setValue(static_cast<int>(upstream.seed));
  d->moreServers = upstream.moreServers;
  d->enableSources();
}

void qSlicerEMTrustConnectionWidget::connectUpstream() {
  Q_D(qSlicerEMTrustConnectionWidget);
  if (!d->session) return;
  try {
    d->session->Connect(upstream());
    d->errorLabel->clear();
    emit upstreamChanged();
  } catch (const std::exception& error) {
    d->fail(error);
  }
  refreshStatus();
}

void qSlicerEMTrustConnectionWidget::disconnectUpstream() {
  Q_D(qSlicerEMTrustConnectionWidget);
  if (!d->session) return;
  try {
    d->session->Disconnect();
    d->errorLabel->clear();
    emit upstreamChanged();
  } catch (const std::exception& error) {
    d->fail(error);
  }
  refreshStatus();
}

void qSlicerEMTrustConnectionWidget::refreshStatus() {
  Q_D(qSlicerEMTrustConnectionWidget);
  d->showStatus(d->session ? d->session->status() : emtrust::SessionStatus{});
}
